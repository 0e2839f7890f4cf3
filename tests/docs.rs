//! The user guide cannot drift from the program: the command line's page is the one the clap
//! definitions write, and every field of the file formats' page parses while every field the
//! parsers accept is on the page.
//!
//! `QMS_BLESS=1 cargo test --test docs` rewrites `docs/cli.md` from the program.

use std::path::Path;

fn blessing() -> bool {
    std::env::var_os("QMS_BLESS").is_some_and(|v| v == "1")
}

#[test]
fn the_command_line_page_is_the_programs_own() {
    let written = qms::cli::reference_markdown();
    let path = Path::new("docs/cli.md");
    if blessing() {
        std::fs::write(path, &written).unwrap();
        return;
    }
    let page = std::fs::read_to_string(path).unwrap_or_default();
    if page != written {
        let line = page
            .lines()
            .zip(written.lines())
            .position(|(a, b)| a != b)
            .unwrap_or_else(|| page.lines().count().min(written.lines().count()));
        panic!(
            "docs/cli.md differs from the command line's definitions from line {} \
             (page: {:?}, program: {:?}); run `QMS_BLESS=1 cargo test --test docs` and commit \
             the page",
            line + 1,
            page.lines().nth(line).unwrap_or("<end>"),
            written.lines().nth(line).unwrap_or("<end>")
        );
    }
}

#[test]
fn the_command_line_page_names_every_subcommand_and_flag() {
    // The generator itself, checked against what the program accepts: a page that missed a
    // subcommand or a flag would be blessed without complaint otherwise.
    let page = qms::cli::reference_markdown();
    for heading in [
        "## `qms`",
        "## `qms run`",
        "## `qms identify`",
        "## `qms sweep`",
        "## `qms sweep merge`",
        "## `qms bench`",
        "## `qms link`",
        "## `qms fk`",
        "## `qms ik`",
        "## `qms dynamics`",
        "## `qms params`",
    ] {
        assert!(page.contains(heading), "no {heading} in the page");
    }
    for flag in [
        "`--controller <",
        "`--wind <",
        "`--shard <",
        "`--jobs <",
        "`--screenshot <",
        "`--mixer-from <",
    ] {
        assert!(page.contains(flag), "no {flag} in the page");
    }
}

/// The file formats' page as (format, table path, fields): `## ...` headings carry a
/// `<!-- format: NAME -->` marker on the next line, `### ...` headings name a table
/// (`` `[rates]` ``, `` `[[waypoints]]` ``, `` `[ric.<channel>]` ``, or "Top level"), and a
/// table row's first cell lists its fields in backticks (`` `a`, `b` ``).
fn documented_tables() -> Vec<(String, String, Vec<String>)> {
    let page = std::fs::read_to_string("docs/formats.md").unwrap();
    let mut tables: Vec<(String, String, Vec<String>)> = Vec::new();
    let mut format: Option<String> = None;
    let mut lines = page.lines().peekable();
    while let Some(line) = lines.next() {
        if line.starts_with("## ") {
            format = lines
                .peek()
                .and_then(|next| next.strip_prefix("<!-- format: "))
                .and_then(|rest| rest.strip_suffix(" -->"))
                .map(str::to_string);
        } else if let (Some(heading), Some(f)) = (line.strip_prefix("### "), &format) {
            let name = heading.trim_matches('`');
            let path = if heading == "Top level" {
                String::new()
            } else if let Some(inner) = name.strip_prefix("[[").and_then(|n| n.strip_suffix("]]")) {
                format!("[{inner}]")
            } else {
                name.trim_start_matches('[')
                    .trim_end_matches(']')
                    .to_string()
            };
            tables.push((f.clone(), path, Vec::new()));
        } else if let (Some(row), Some(table), Some(_)) =
            (line.strip_prefix("| `"), tables.last_mut(), &format)
        {
            let cell = row.split(" |").next().unwrap_or("");
            for name in cell.split(", ") {
                table.2.push(name.trim_matches('`').to_string());
            }
        }
    }
    tables
}

/// A document with an unknown field `zz_probe` in the table at `path` (`rates`,
/// `[waypoints]` for an array of tables, `ric.<channel>` with a channel put in).
fn probe(path: &str) -> String {
    let path = path.replace("<channel>", "x");
    if path.is_empty() {
        "zz_probe = 1\n".to_string()
    } else {
        // `[x]` for a table, `[[x]]` for an array of tables (its path is `[x]`).
        format!("[{path}]\nzz_probe = 1\n")
    }
}

/// The fields the parser accepts in the table the probe put `zz_probe` in, from its
/// "unknown field `zz_probe`, expected one of `a`, `b`" refusal.
fn accepted_fields(format: &str, path: &str) -> Vec<String> {
    let text = probe(path);
    let refusal = match format {
        "params" => qms::Params::from_toml_str(&text, None)
            .err()
            .map(|e| e.to_string()),
        "scenario" => qms::scenario::ScenarioFile::parse(&text, None)
            .err()
            .map(|e| e.to_string()),
        "sweep" => qms::sweep::spec::SweepFile::parse(&text, None)
            .err()
            .map(|e| e.to_string()),
        "vehicle" => {
            let text = if path.is_empty() {
                format!("urdf = \"v.urdf\"\n{text}")
            } else {
                text
            };
            qms::vehicle::file::VehicleFile::parse(&text, None)
                .err()
                .map(|e| e.to_string())
        }
        other => panic!("docs/formats.md: no parser for the format `{other}`"),
    };
    let refusal = refusal
        .unwrap_or_else(|| panic!("the {format} parser took an unknown field in `[{path}]`"));
    let (_, expected) = refusal
        .split_once("unknown field `zz_probe`, expected ")
        .unwrap_or_else(|| panic!("the {format} parser's refusal of `[{path}]`: {refusal}"));
    // serde's list: "`a`", "`a` or `b`", "one of `a`, `b`, `c`": the names in backticks.
    let expected = expected.lines().next().unwrap_or("");
    expected
        .split('`')
        .skip(1)
        .step_by(2)
        .map(str::to_string)
        .collect()
}

#[test]
fn every_documented_field_parses_and_every_accepted_field_is_documented() {
    let tables = documented_tables();
    let mut checked = 0;
    for (format, path, fields) in &tables {
        // A table's fields on the page: its rows and its documented sub-tables.
        let mut documented: Vec<String> = fields.clone();
        for (f, sub, _) in &tables {
            let parent = sub.trim_start_matches('[').trim_end_matches(']');
            let rest = if path.is_empty() {
                Some(parent)
            } else {
                parent.strip_prefix(&format!("{path}."))
            };
            // A direct child: one more name, no dot.
            if let Some(child) =
                rest.filter(|r| f == format && sub != path && !r.is_empty() && !r.contains('.'))
            {
                documented.push(child.to_string());
            }
        }
        documented.sort();
        documented.dedup();
        let mut accepted = accepted_fields(format, path);
        accepted.sort();
        let missing: Vec<_> = accepted
            .iter()
            .filter(|f| !documented.contains(f))
            .collect();
        let unknown: Vec<_> = documented
            .iter()
            .filter(|f| !accepted.contains(f))
            .collect();
        assert!(
            missing.is_empty() && unknown.is_empty(),
            "docs/formats.md, {format} `[{path}]`: accepted but not documented {missing:?}; \
             documented but refused {unknown:?}"
        );
        checked += accepted.len();
    }
    // The parameter file's sections inside a scenario are the parameter file's own.
    let mut in_scenario = accepted_fields("scenario", "params");
    in_scenario.sort();
    let mut sections: Vec<String> = tables
        .iter()
        .filter(|(f, p, _)| f == "params" && !p.is_empty())
        .map(|(_, p, _)| p.clone())
        .collect();
    sections.sort();
    assert_eq!(in_scenario, sections, "a scenario's [params] sections");
    assert!(
        checked > 150,
        "only {checked} fields checked: is the page's layout parsed?"
    );
}
