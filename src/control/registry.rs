//! Controllers a user's crate brings: registered once under a name, before the front end
//! starts (`qms::cli::main_with`, `qms::web::start_with`), they are flown by name everywhere
//! a built-in one is: `qms run --controller NAME`, sweeps, compare mode, links and
//! recordings, the scoreboard.

use super::{ControlLaw, ControllerKind};
use std::sync::{Arc, RwLock};

/// A controller to register: its law (which holds its own gains) and sample period.
#[derive(Clone, Debug)]
pub struct CustomController {
    /// The law; its [`ControlLaw::name`] is the name it is flown by (lower case letters,
    /// digits, `_` and `-`, not a built-in's).
    pub law: Arc<dyn ControlLaw>,
    /// Its sample period, s (a whole multiple of the scenario's plant step).
    pub period_s: f64,
}

struct Registered {
    name: &'static str,
    law: Arc<dyn ControlLaw>,
    period_s: f64,
}

static REGISTRY: RwLock<Vec<Registered>> = RwLock::new(Vec::new());

/// The most controllers that can be registered.
pub const MAX_CUSTOM: usize = 64;

/// A sample period is a positive finite number of seconds.
fn check_period(name: &str, period_s: f64) -> Result<(), String> {
    if period_s.is_finite() && period_s > 0.0 {
        Ok(())
    } else {
        Err(format!(
            "controller `{name}`: period_s must be a positive number of seconds, got {period_s}"
        ))
    }
}

/// Register a controller; its kind. Refused with a message naming the problem: a name that is
/// empty, not lower case letters, digits, `_` or `-`, a built-in's or already registered; a
/// period that is not a positive finite number; more than [`MAX_CUSTOM`].
pub fn register(controller: CustomController) -> Result<ControllerKind, String> {
    let name = controller.law.name().to_owned();
    let valid = !name.is_empty()
        && name
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_' || c == '-');
    if !valid {
        return Err(format!(
            "controller name `{name}`: use lower case letters, digits, `_` and `-`"
        ));
    }
    if name == "all" || ControllerKind::ALL.iter().any(|k| k.name() == name) {
        return Err(format!("controller name `{name}` is taken by a built-in"));
    }
    check_period(&name, controller.period_s)?;
    let mut registry = REGISTRY.write().unwrap_or_else(|e| e.into_inner());
    if registry.iter().any(|r| r.name == name) {
        return Err(format!("controller `{name}` is already registered"));
    }
    if registry.len() >= MAX_CUSTOM {
        return Err(format!(
            "at most {MAX_CUSTOM} controllers can be registered"
        ));
    }
    let index = registry.len() as u8;
    registry.push(Registered {
        name: Box::leak(name.into_boxed_str()),
        law: controller.law,
        period_s: controller.period_s,
    });
    Ok(ControllerKind::Custom(index))
}

/// Register a controller, or replace the law and period registered under its name (its
/// kind, and so its colour and place in every list, kept): how a notebook that runs a cell
/// again, or the Python package flying a new controller object under the same name,
/// registers. Runs already built keep the law they were built with. Refused as
/// [`register`] refuses, but for the name being taken by a registered controller.
pub fn register_or_replace(controller: CustomController) -> Result<ControllerKind, String> {
    {
        let mut registry = REGISTRY.write().unwrap_or_else(|e| e.into_inner());
        let name = controller.law.name();
        if let Some(i) = registry.iter().position(|r| r.name == name) {
            check_period(name, controller.period_s)?;
            registry[i].law = controller.law;
            registry[i].period_s = controller.period_s;
            return Ok(ControllerKind::Custom(i as u8));
        }
    }
    register(controller)
}

/// The registered controllers, in the order they were registered.
pub fn registered() -> Vec<ControllerKind> {
    let registry = REGISTRY.read().unwrap_or_else(|e| e.into_inner());
    (0..registry.len() as u8)
        .map(ControllerKind::Custom)
        .collect()
}

/// A registered controller's name (`?` for an index never registered).
pub(super) fn name(index: u8) -> &'static str {
    let registry = REGISTRY.read().unwrap_or_else(|e| e.into_inner());
    registry.get(usize::from(index)).map_or("?", |r| r.name)
}

/// A registered controller's law and period.
pub(super) fn law(index: u8) -> Option<(Arc<dyn ControlLaw>, f64)> {
    let registry = REGISTRY.read().unwrap_or_else(|e| e.into_inner());
    registry
        .get(usize::from(index))
        .map(|r| (Arc::clone(&r.law), r.period_s))
}

/// A registered controller by name.
pub(super) fn find(name: &str) -> Option<ControllerKind> {
    let registry = REGISTRY.read().unwrap_or_else(|e| e.into_inner());
    registry
        .iter()
        .position(|r| r.name == name)
        .map(|i| ControllerKind::Custom(i as u8))
}
