//! Any vehicle (`vehicle`, `articulated`), one test binary: `pinocchio` (the dynamics against
//! Pinocchio's on the same URDFs), `laws` (energy, momentum, hover, the crash, the paper's
//! vehicle file against its closed form), `input` (bad vehicles, each a clear error), `cli`
//! (the command line as a user runs it).

mod cli;
mod input;
mod laws;
mod paper_loop;
mod pinocchio;
