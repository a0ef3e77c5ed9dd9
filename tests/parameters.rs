//! The parameter table (src/request) is the one source of every model
//! parameter: its defaults are the request's, the stages check its ranges,
//! every command that runs the model has its flags, the page's fields take
//! their limits from it, and docs/parameters.md is generated from it.

use std::process::Command;

use texroll::request::{Apply, Group, PARAMETERS};
use texroll::RrcRequest;

fn at<'a>(v: &'a serde_json::Value, path: &str) -> Option<&'a serde_json::Value> {
    path.split('.').try_fold(v, |v, k| v.get(k))
}

#[test]
fn docs_parameters_md_is_the_tables() {
    let docs = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/parameters.md")).unwrap();
    assert!(
        docs == texroll::request::markdown(),
        "docs/parameters.md is stale: regenerate it with `cargo run -- params --markdown > docs/parameters.md`"
    );
}

#[test]
fn the_defaults_are_the_requests() {
    let request = serde_json::to_value(RrcRequest::default()).unwrap();
    for p in PARAMETERS.iter().filter(|p| p.apply != Apply::SplitColumns) {
        let value = at(&request, p.field).and_then(|v| v.as_f64());
        assert_eq!(
            value, p.default,
            "{}: the request's default against the table's",
            p.field
        );
    }
}

/// The default request, with what makes `field` count: the ring for the
/// ring's parameters, a flexible road (two masses) for a road's.
fn base_for(field: &str) -> serde_json::Value {
    let mut json = serde_json::to_value(RrcRequest::default()).unwrap();
    if field.starts_with("tyre.tyre.ring.") {
        json["tyre"]["tyre"]["belt_edges"] = "ring".into();
    }
    if field.starts_with("run.flexible_road.") {
        json["run"]["flexible_road"] = serde_json::json!({
            "model": {"kind": "two-mass", "m1_kg": 0.5, "m2_kg": 0.01, "stiffness_n_per_m": 1e7, "damping_ns_per_m": 100.0},
            "plate_area_m2": 1.2566e-3,
        });
    }
    json
}

/// A request whose field is `value`, set past the table's own checks
/// (`set_in_json` sets, `with_parameters` would check).
fn with_raw(field: &str, value: f64) -> RrcRequest {
    let mut json = base_for(field);
    texroll::request::set_in_json(&mut json, texroll::request::parameter(field), value).unwrap();
    serde_json::from_value(json).unwrap()
}

/// Whether `e` is a refusal of `field`'s value for its range.
fn out_of_range(e: &str, field: &str) -> bool {
    e.contains(&format!("`{field}`")) && e.contains("must lie between")
}

#[test]
fn the_stages_check_the_tables_ranges() {
    // Just inside each end passes, just outside fails naming the field.
    for p in PARAMETERS.iter().filter(|p| p.apply != Apply::SplitColumns) {
        let step = if p.integer {
            1.0
        } else {
            (p.max - p.min).abs().max(p.max.abs()) * 1e-9
        };
        for (value, ok) in [
            (p.min, true),
            (p.max, true),
            (p.max + step, false),
            (p.min - step, false),
        ] {
            if value < 0.0 && p.integer {
                continue;
            }
            // An even count's odd end is refused for its parity (tested in src/request).
            if p.even && value as u64 % 2 == 1 {
                continue;
            }
            let outcome = with_raw(p.field, value).validate();
            // The tyre's construction and the grid's columns are related
            // (a rim inside the tyre, columns inside the belt): at an end of
            // its range a value may break a relation with the default's
            // other fields, but never its own range.
            let related = p.group == Group::Tyre || p.field == "tyre.grid.columns";
            if ok && related {
                if let Err(e) = &outcome {
                    assert!(!out_of_range(&e.to_string(), p.field), "{} = {value}: {e}", p.field);
                }
            } else if ok {
                assert!(outcome.is_ok(), "{} = {value}: {outcome:?}", p.field);
            } else {
                let e = outcome.expect_err(&format!("{} = {value} passed", p.field)).to_string();
                assert!(e.contains(p.field), "{} = {value}: {e}", p.field);
                if related {
                    assert!(out_of_range(&e, p.field), "{} = {value}: {e}", p.field);
                }
            }
        }
    }
}

fn help(command: &str) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_texroll"))
        .args([command, "--help"])
        .output()
        .unwrap();
    assert!(out.status.success());
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn every_command_that_runs_the_model_has_every_flag() {
    for command in ["rrc", "batch", "bands", "sweep", "regress", "campaign", "tyre"] {
        let text = help(command);
        for p in PARAMETERS {
            // A sweep takes lists of speeds and loads in their place; a
            // flexible road comes in a file (`--road FIT.json`), not flags;
            // `tyre` builds the tyre alone, at an operating point.
            if (command == "sweep" && p.group == Group::Operating)
                || p.group == Group::Road
                || (command == "tyre" && !matches!(p.group, Group::Operating | Group::Belt | Group::Tyre))
            {
                continue;
            }
            assert!(
                text.contains(&format!("--{} ", p.flag)) || text.contains(&format!("--{} <", p.flag)),
                "texroll {command} has no --{}",
                p.flag
            );
        }
    }
}

#[test]
fn a_flag_reaches_its_field_in_the_flags_unit() {
    let p = |flag| texroll::request::by_flag(flag).unwrap();
    let r = RrcRequest::default()
        .with_parameters(&[
            (p("contact-margin-mm"), p("contact-margin-mm").field_value(20.0)),
            (p("tread-loss-factor"), 0.2),
            (p("windows"), 3.0),
        ])
        .unwrap();
    assert!((r.tyre.grid.contact_margin_m - 0.02).abs() < 1e-15);
    assert_eq!(r.run.tread.loss_factor(), Some(0.2));
    assert_eq!(r.run.tread.damping_ns_per_m(), None);
    assert_eq!(r.run.measured_windows, 3);
    let e = RrcRequest::default()
        .with_parameters(&[(p("nt"), 9.0)])
        .unwrap_err()
        .to_string();
    assert!(e.contains("tyre.grid.nt") && e.contains("between 1 and 8"), "{e}");
    // Either/or laws: one or the other, named both.
    let both =
        RrcRequest::default().with_parameters(&[(p("tread-damping-ns-per-m"), 4.0), (p("tread-loss-factor"), 0.2)]);
    let e = both.unwrap_err().to_string();
    assert!(
        e.contains("run.tread.loss_factor") && e.contains("run.tread.damping_ns_per_m"),
        "{e}"
    );
}

#[test]
fn an_either_or_law_is_one_law_in_the_request_json() {
    use texroll::contact::TreadLoss;
    use texroll::tyre::BeltDamping;
    let from = |json: &str| serde_json::from_str::<RrcRequest>(json);
    // Both laws of a pair in one request: refused, both fields named.
    for json in [
        r#"{"run": {"tread": {"damping_ns_per_m": 4, "loss_factor": 0.2}}}"#,
        r#"{"tyre": {"tyre": {"damping_alpha_per_s": 300, "damping_ratio": 0.05}}}"#,
    ] {
        let e = from(json).unwrap_err().to_string();
        let (a, b) = if json.contains("loss_factor") {
            ("run.tread.loss_factor", "run.tread.damping_ns_per_m")
        } else {
            ("tyre.tyre.damping_ratio", "tyre.tyre.damping_alpha_per_s")
        };
        assert!(e.contains(a) && e.contains(b), "{json}: {e}");
    }
    // One law given: that law, and the request written back names it alone.
    let r = from(r#"{"run": {"tread": {"loss_factor": 0.2}}, "tyre": {"tyre": {"damping_ratio": 0.05}}}"#).unwrap();
    assert_eq!(r.run.tread.loss, TreadLoss::ConstantLoss { loss_factor: 0.2 });
    assert_eq!(r.tyre.tyre.damping, BeltDamping::Modal { ratio: 0.05 });
    let written = serde_json::to_value(&r).unwrap();
    assert!(at(&written, "run.tread.damping_ns_per_m").is_none(), "{written}");
    assert!(at(&written, "tyre.tyre.damping_alpha_per_s").is_none(), "{written}");
    assert_eq!(serde_json::from_value::<RrcRequest>(written).unwrap(), r);
    // An explicit null is not "the other law": it is named.
    let e = from(r#"{"run": {"tread": {"damping_ns_per_m": null, "loss_factor": 0.2}}}"#)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("run.tread.damping_ns_per_m must be a number, not null"),
        "{e}"
    );
    // The ring's damping is modal: an α it would not run is refused.
    let ring = from(r#"{"tyre": {"tyre": {"belt_edges": "ring", "damping_alpha_per_s": 300}}}"#).unwrap();
    let e = ring.validate().unwrap_err().to_string();
    assert!(
        e.contains("tyre.tyre.damping_alpha_per_s") && e.contains("damping_ratio"),
        "{e}"
    );
    // Neither: the seed's damper d = 5 N·s/m and α = 500 1/s, written as before.
    let d = from("{}").unwrap();
    assert_eq!(d.run.tread.loss, TreadLoss::Damper { damping_ns_per_m: 5.0 });
    assert_eq!(d.tyre.tyre.damping, BeltDamping::Rayleigh { alpha_per_s: 500.0 });
    let written = serde_json::to_value(&d).unwrap();
    assert_eq!(
        at(&written, "run.tread.damping_ns_per_m").and_then(|v| v.as_f64()),
        Some(5.0)
    );
    assert!(at(&written, "run.tread.loss_factor").is_none());
    // A flag's law takes the place of the other in a request that had it.
    let p = |flag| texroll::request::by_flag(flag).unwrap();
    let back = r
        .with_parameters(&[(p("tread-damping-ns-per-m"), 4.0), (p("belt-alpha-per-s"), 300.0)])
        .unwrap();
    assert_eq!(back.run.tread.loss, TreadLoss::Damper { damping_ns_per_m: 4.0 });
    assert_eq!(back.tyre.tyre.damping, BeltDamping::Rayleigh { alpha_per_s: 300.0 });
}

fn read(path: &str) -> String {
    std::fs::read_to_string(format!("{}/{path}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

#[test]
fn the_pages_table_is_current_and_its_fields_are_the_tables() {
    assert!(
        read("www/parameters.js") == texroll::request::javascript(),
        "www/parameters.js is stale: regenerate it with `cargo run -- params --js > www/parameters.js`"
    );
    let rrc = read("www/rrc.js");
    let html = read("www/index.html");
    let block = &rrc[rrc.find("const MODEL_FIELDS = {").unwrap()..];
    let block = &block[..block.find("\n};").unwrap()];
    let mut flags = Vec::new();
    for line in block.lines().filter(|l| l.contains("flag: '")) {
        let id = line
            .trim()
            .split(':')
            .next()
            .unwrap()
            .trim_matches(|c| c == '\'' || c == ' ');
        let flag = line.split("flag: '").nth(1).unwrap().split('\'').next().unwrap();
        assert!(
            texroll::request::by_flag(flag).is_some(),
            "www/rrc.js: field {id} names --{flag}, not in the table"
        );
        assert!(
            html.contains(&format!("<input id=\"{id}\"")),
            "www/index.html has no input {id}"
        );
        // Its limits and default come from the table, not from the HTML.
        let input = &html[html.find(&format!("<input id=\"{id}\"")).unwrap()..];
        let input = &input[..input.find('>').unwrap()];
        assert!(
            !input.contains(" min=") && !input.contains(" max=") && !input.contains(" value="),
            "{input}"
        );
        flags.push(flag.to_string());
    }
    // The page reaches every option of the contact model the table lists,
    // but the CLI-only grid studies (n_t aside) and run controls.
    let cli_only = [
        "contact-margin-mm",
        "max-lat-order",
        "max-circ-order",
        "texture-clearance-mm",
        // The page's tread is eight columns (its centre rib counts in them).
        "columns",
        "columns-per-column",
        "tolerance-m",
        "frames",
        "animation-frames",
    ];
    // The tyre's construction: its fields are made from the table's group
    // (www/rrc.js, buildConstructionFields) into the page's two fieldsets.
    let made_from_table = rrc.contains("const CONSTRUCTION = PARAMETERS.filter((p) => p.group === 'tyre');")
        && html.contains("<fieldset id=\"construction-fields\">")
        && html.contains("<fieldset id=\"construction-ring-fields\">");
    assert!(
        made_from_table,
        "www/rrc.js no longer makes the construction's fields from the table"
    );
    for p in PARAMETERS {
        // A flexible road comes from the page's road fit (www/road.js), as a whole.
        if p.group == Group::Road || p.group == Group::Tyre {
            continue;
        }
        assert!(
            flags.iter().any(|f| f == p.flag) || cli_only.contains(&p.flag),
            "the page has no field for --{}",
            p.flag
        );
    }
}

#[test]
fn the_indentations_loss_law_is_an_optional_field_of_the_tread() {
    use texroll::contact::IndentationLoss;
    let from = |json: &str| serde_json::from_str::<RrcRequest>(json);
    // Left out: the seed's elastic contact spring, and written back without it.
    let d = from("{}").unwrap();
    assert_eq!(d.run.tread.indentation, IndentationLoss::Elastic);
    assert!(at(&serde_json::to_value(&d).unwrap(), "run.tread.indentation_loss_factor").is_none());
    // Given: the compound's loss factor, round trip through the JSON.
    let r = from(r#"{"run": {"tread": {"indentation_loss_factor": 0.2}}}"#).unwrap();
    assert_eq!(
        r.run.tread.indentation,
        IndentationLoss::ConstantLoss { loss_factor: 0.2 }
    );
    assert_eq!(
        serde_json::from_value::<RrcRequest>(serde_json::to_value(&r).unwrap()).unwrap(),
        r
    );
    // A null is named; out of the table's range is named with the range.
    let e = from(r#"{"run": {"tread": {"indentation_loss_factor": null}}}"#)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("run.tread.indentation_loss_factor must be a number, not null"),
        "{e}"
    );
    let e = from(r#"{"run": {"tread": {"indentation_loss_factor": 0.9}}}"#)
        .unwrap()
        .validate()
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("run.tread.indentation_loss_factor") && e.contains("0.02"),
        "{e}"
    );
    // The flag reaches the field.
    let p = texroll::request::by_flag("indentation-loss-factor").unwrap();
    let r = RrcRequest::default().with_parameters(&[(p, 0.1)]).unwrap();
    assert_eq!(
        r.run.tread.indentation,
        IndentationLoss::ConstantLoss { loss_factor: 0.1 }
    );
}
