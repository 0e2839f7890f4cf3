//! The command line's reference page (`docs/cli.md`), written from the clap definitions
//! themselves, so the page cannot drift from the program: `tests/docs.rs` fails when the
//! committed page differs from what this writes (and rewrites it with `QMS_BLESS=1`).

use clap::{Arg, ArgAction, Command};
use std::fmt::Write as _;

/// The page's Markdown: every subcommand (recursively) with its description, its usage line
/// and a table of its arguments (name, values, default, help).
pub fn reference_markdown() -> String {
    let mut cmd = <super::Cli as clap::CommandFactory>::command();
    cmd.build();
    let mut page = String::from(
        "# The command line\n\n\
         <!-- Written by `QMS_BLESS=1 cargo test --test docs` from the program's own \
         definitions (src/cli/reference.rs); edit the doc comments in src/cli/, not this \
         page. -->\n\n\
         `qms` is the program `cargo build --release` writes to `target/release/qms` \
         (`cargo run --release -- ARGS` runs it). Without a subcommand it opens the app; the \
         subcommands run headless. Every command takes `--help` (and `-h` for a summary). \
         The files they read are described in [file formats](formats.md).\n",
    );
    section(&mut page, &cmd, "qms");
    page
}

fn section(page: &mut String, cmd: &Command, path: &str) {
    let _ = write!(page, "\n## `{path}`\n\n");
    if let Some(about) = cmd.get_long_about().or(cmd.get_about()) {
        let _ = write!(page, "{}\n\n", prose(&about.to_string()));
    }
    let usage = cmd.clone().render_usage().to_string();
    let usage = usage.trim().trim_start_matches("Usage:").trim();
    let _ = write!(page, "    {usage}\n\n");
    let args: Vec<&Arg> = cmd
        .get_arguments()
        .filter(|a| !a.is_hide_set())
        .filter(|a| {
            !matches!(
                a.get_action(),
                ArgAction::Help | ArgAction::HelpShort | ArgAction::HelpLong | ArgAction::Version
            )
        })
        .collect();
    if !args.is_empty() {
        page.push_str("| argument | values | default | what it does |\n|---|---|---|---|\n");
        for arg in args {
            let _ = writeln!(
                page,
                "| {} | {} | {} | {} |",
                name(arg),
                cell(&values(arg)),
                cell(&default(arg)),
                cell(&prose(
                    &arg.get_long_help()
                        .or(arg.get_help())
                        .map(|h| h.to_string())
                        .unwrap_or_default()
                ))
            );
        }
        page.push('\n');
    }
    let subs: Vec<&Command> = cmd
        .get_subcommands()
        .filter(|s| !s.is_hide_set() && s.get_name() != "help")
        .collect();
    if !subs.is_empty() {
        page.push_str("Subcommands: ");
        let list: Vec<String> = subs
            .iter()
            .map(|s| {
                let full = format!("{path} {}", s.get_name());
                format!("[`{full}`](#{})", anchor(&full))
            })
            .collect();
        page.push_str(&list.join(", "));
        page.push_str(".\n");
    }
    for sub in subs {
        section(page, sub, &format!("{path} {}", sub.get_name()));
    }
}

/// `--controller <NAME>`, `-o, --out <DIR>` or `<SPEC>` for a positional.
fn name(arg: &Arg) -> String {
    let value = arg
        .get_value_names()
        .map(|v| {
            v.iter()
                .map(|n| format!("<{n}>"))
                .collect::<Vec<_>>()
                .join(" ")
        })
        .unwrap_or_else(|| format!("<{}>", arg.get_id().as_str().to_uppercase()));
    let takes_value = arg.get_num_args().is_some_and(|n| n.takes_values());
    let flag = match (arg.get_short(), arg.get_long()) {
        (Some(s), Some(l)) => format!("-{s}, --{l}"),
        (None, Some(l)) => format!("--{l}"),
        (Some(s), None) => format!("-{s}"),
        (None, None) => return format!("`{value}`"),
    };
    if takes_value {
        format!("`{flag} {value}`")
    } else {
        format!("`{flag}`")
    }
}

fn values(arg: &Arg) -> String {
    let possible: Vec<String> = arg
        .get_possible_values()
        .iter()
        .filter(|v| !v.is_hide_set())
        .map(|v| format!("`{}`", v.get_name()))
        .collect();
    let mut s = possible.join(", ");
    if matches!(arg.get_action(), ArgAction::Append) {
        if !s.is_empty() {
            s.push_str("; ");
        }
        s.push_str("repeatable");
    }
    s
}

fn default(arg: &Arg) -> String {
    if matches!(arg.get_action(), ArgAction::SetTrue) {
        return String::new();
    }
    let d: Vec<String> = arg
        .get_default_values()
        .iter()
        .map(|v| format!("`{}`", v.to_string_lossy()))
        .collect();
    d.join(", ")
}

/// Doc-comment text as one Markdown paragraph per blank-line-separated block.
fn prose(text: &str) -> String {
    text.split("\n\n")
        .map(|p| p.split_whitespace().collect::<Vec<_>>().join(" "))
        .filter(|p| !p.is_empty())
        .collect::<Vec<_>>()
        .join("\n\n")
}

/// A table cell: one line, `|` escaped.
fn cell(text: &str) -> String {
    text.replace("\n\n", " ").replace('|', "\\|")
}

/// mdBook's heading id: lower case, letters, digits, `-` and `_` kept, spaces to `-`.
fn anchor(heading: &str) -> String {
    heading
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}
