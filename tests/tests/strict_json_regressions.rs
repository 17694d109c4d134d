//! Regressions of the reader found by a seeded fuzz of about 14,000 inputs, one test per class,
//! each through both entry points (a scenario for `errant run`, a line for `errant impact`).
//! What is strict is RFC 8259; see `core/src/config/json.rs` and `core/src/config/read.rs`.

use errant_core::config::json::{self, MAX_DEPTH};
use errant_core::config::{self, scenario::parse_scenario, RawImpactCase};
use errant_core::error::DOCUMENT;
use errant_core::Error;

const V: &str = r#""heading_deg": -20, "velocity_mps": [15.9, -5.8]"#;

fn scenario_error(text: &str) -> Error {
    parse_scenario(text.as_bytes()).expect_err(text)
}

fn impact_error(line: &str) -> Error {
    config::parse::<RawImpactCase>(line.as_bytes())
        .and_then(|raw| raw.to_case())
        .expect_err(line)
}

fn json_error(field: &'static str, reason: &'static str) -> Error {
    Error::Json { field, reason }
}

#[test]
fn a_duplicated_section_is_refused_not_dropped() {
    // Cause: serde-json-core's map reading let a later key overwrite an earlier one, so the
    // first `median` object vanished and the run used slope 6.
    let e = scenario_error(r#"{"median": {"slope": 4}, "median": {"width_m": 30}}"#);
    assert_eq!(e, Error::Duplicate { field: "median" });
    assert_eq!(e.to_string(), "median: given twice (duplicate key)");
    assert_eq!(
        impact_error(&format!(
            r#"{{{V}, "barrier": {{"mass_kg": 1e7}}, "barrier": null}}"#
        )),
        Error::Duplicate { field: "barrier" }
    );
}

#[test]
fn a_duplicated_value_is_refused_even_after_a_null() {
    // Cause: as above; the impact line solved with the second impulse_ratio, mu = 9.
    assert_eq!(
        impact_error(&format!(
            r#"{{{V}, "impulse_ratio": 0.3, "impulse_ratio": 9}}"#
        )),
        Error::Duplicate {
            field: "impulse_ratio"
        }
    );
    // A `null` reads as absent, but the key was still given: the seen-key list catches it.
    for (text, field) in [
        (r#"{"median": {"slope": null, "slope": 4}}"#, "median.slope"),
        (r#"{"median": {"slope": 4, "slope": null}}"#, "median.slope"),
        (
            r#"{"impact": {"impulse_ratio": 0.3, "impulse_ratio": 9}}"#,
            "impact.impulse_ratio",
        ),
        (
            r#"{"vehicle": {"mass_kg": 1500, "mass_kg": null}}"#,
            "vehicle.mass_kg",
        ),
        (
            r#"{"vehicle": {"preset": "d_class_sedan", "preset": "d_class_sedan"}}"#,
            "vehicle.preset",
        ),
        (
            r#"{"controls": null, "controls": {"steering": "held"}}"#,
            "controls",
        ),
    ] {
        assert_eq!(scenario_error(text), Error::Duplicate { field }, "{text}");
    }
    assert_eq!(
        impact_error(&format!(r#"{{{V}, "heading_deg": 10}}"#)),
        Error::Duplicate {
            field: "heading_deg"
        }
    );
    // The same key in two different objects is not a duplicate.
    let s =
        parse_scenario(br#"{"vehicle": {"mass_kg": 1500}, "impact": {"barrier_mass_kg": 1e6}}"#);
    assert!(s.is_ok(), "{s:?}");
}

#[test]
fn numbers_that_are_not_json_are_refused_at_their_field() {
    // Cause: serde-json-core parses numbers leniently (a '+', leading zeros, a bare '.', no
    // digits after '.') and stops at the first byte that does not fit.
    for bad in [
        "+1", ".5", "01", "1.", "1e", "1e+", "-", "-01", "00", "1.5.2", "4x", "0x10", "1_0",
    ] {
        assert_eq!(
            scenario_error(&format!(r#"{{"median": {{"slope": {bad}}}}}"#)),
            json_error("median.slope", json::NOT_A_NUMBER),
            "{bad}"
        );
        assert_eq!(
            impact_error(&format!(r#"{{{V}, "impulse_ratio": {bad}}}"#)),
            json_error("impulse_ratio", json::NOT_A_NUMBER),
            "{bad}"
        );
        assert_eq!(
            impact_error(&format!(
                r#"{{"heading_deg": -20, "velocity_mps": [15.9, {bad}]}}"#
            )),
            json_error("velocity_mps", json::NOT_A_NUMBER),
            "{bad}"
        );
    }
    for bad in ["NaN", "Infinity"] {
        assert_eq!(
            scenario_error(&format!(r#"{{"solver": {{"dt_s": {bad}}}}}"#)),
            json_error("solver.dt_s", json::NOT_FINITE_LITERAL),
            "{bad}"
        );
    }
    assert_eq!(
        scenario_error(r#"{"solver": {"dt_s": -Infinity}}"#),
        json_error("solver.dt_s", json::NOT_A_NUMBER)
    );
    // Every form RFC 8259 allows is still read, to the nearest f64.
    for (good, value) in [
        ("4", 4.0),
        ("4.0", 4.0),
        ("4e0", 4.0),
        ("0.4E+1", 4.0),
        ("40e-1", 4.0),
    ] {
        let s = parse_scenario(format!(r#"{{"median": {{"slope": {good}}}}}"#).as_bytes());
        assert_eq!(s.map(|s| s.median.slope), Ok(value), "{good}");
    }
    let s = parse_scenario(br#"{"median": {"barrier_offset_m": -0}}"#).unwrap();
    assert_eq!(s.median.barrier_offset_m, 0.0);
}

#[test]
fn an_unknown_top_level_key_names_the_key_and_the_document() {
    // Cause: the top-level object's scope was "", so the error's field was empty.
    let e = scenario_error(r#"{"foo": 1}"#);
    match e {
        Error::UnknownField { scope, name } => {
            assert_eq!((scope, name.as_str()), (DOCUMENT, "foo"))
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(e.field(), "$");
    assert_eq!(e.to_string(), "unknown field `foo` at the top level");
    let e = impact_error(&format!(r#"{{{V}, "foo": 1}}"#));
    assert_eq!(e.field(), DOCUMENT);
    assert_eq!(e.to_string(), "unknown field `foo` at the top level");
}

#[test]
fn document_level_faults_are_named_by_the_document_path() {
    // Cause: serde-json-core's end-of-input check and type errors before any key had no field,
    // and the reader reported them with field "".
    // `@` stands for the object: a scenario's, then an impact line's.
    let cases: [(&str, &'static str); 9] = [
        ("@ x", json::TRAILING),
        ("@ {}", json::TRAILING),
        ("@\n@\n", json::TRAILING),
        ("@,", json::TRAILING),
        ("", "empty input (one JSON object was expected)"),
        (" \n\t ", "empty input (one JSON object was expected)"),
        (
            "[@]",
            "the input must be one JSON object ({...}), not another value",
        ),
        (
            "6",
            "the input must be one JSON object ({...}), not another value",
        ),
        ("@ \u{feff}", json::MISPLACED_BOM),
    ];
    for (text, reason) in cases {
        let text = text.replace('@', r#"{"median": {}}"#);
        assert_eq!(
            scenario_error(&text),
            json_error(DOCUMENT, reason),
            "{text:?}"
        );
        let line = text.replace(r#"{"median": {}}"#, &format!("{{{V}}}"));
        assert_eq!(
            impact_error(&line),
            json_error(DOCUMENT, reason),
            "{line:?}"
        );
    }
    assert_eq!(
        scenario_error("{} x").to_string(),
        "invalid JSON: trailing characters after the object"
    );
}

#[test]
fn a_truncated_document_names_the_object_it_was_cut_in() {
    // Cause: the end of input was reported with the field of the last value started, or "".
    for (text, field) in [
        ("{", DOCUMENT),
        (r#"{"median": {"slope": 4}"#, DOCUMENT),
        (r#"{"median": {"slope": 4"#, "median"),
        (r#"{"median": {"slope": "#, "median.slope"),
        (r#"{"median": {"slo"#, "median"),
        (r#"{"controls": {"steering": "he"#, "controls.steering"),
    ] {
        let e = scenario_error(text);
        assert_eq!(e.field(), field, "{text}: {e}");
        assert!(matches!(e, Error::Json { .. }), "{text}: {e:?}");
    }
    assert_eq!(
        impact_error(r#"{"heading_deg": -20, "velocity_mps": [15.9, "#).field(),
        "velocity_mps"
    );
}

#[test]
fn a_leading_byte_order_mark_is_skipped_and_a_later_one_refused() {
    // Cause: serde-json-core does not know the BOM; it was reported as "wrong type" with no
    // field. RFC 8259 §8.1 lets a parser ignore a leading one.
    let with_bom = "\u{feff}{\"median\": {\"slope\": 4}}";
    assert_eq!(
        parse_scenario(with_bom.as_bytes()).unwrap().median.slope,
        4.0
    );
    let line = format!("\u{feff}{{{V}}}");
    assert!(config::parse::<RawImpactCase>(line.as_bytes()).is_ok());
    for (text, field) in [
        ("\u{feff}\u{feff}{}", DOCUMENT),
        (" \u{feff}{}", DOCUMENT),
        ("{\u{feff}\"median\": {}}", DOCUMENT),
        ("{\"median\": \u{feff}{}}", "median"),
    ] {
        assert_eq!(
            scenario_error(text),
            json_error(field, json::MISPLACED_BOM),
            "{text:?}"
        );
    }
    // Inside a string U+FEFF is a character like any other (here: not a preset name).
    assert_eq!(
        scenario_error("{\"vehicle\": {\"preset\": \"\u{feff}\"}}").field(),
        "vehicle.preset"
    );
}

#[test]
fn strings_need_valid_escapes_and_utf8() {
    for (text, field) in [
        (
            r#"{"controls": {"steering": "h\eld"}}"#,
            "controls.steering",
        ),
        (r#"{"controls": {"steering": "\u12"}}"#, "controls.steering"),
        (
            r#"{"controls": {"steering": "\uD800"}}"#,
            "controls.steering",
        ),
        (
            r#"{"controls": {"steering": "\uDC00\uD800"}}"#,
            "controls.steering",
        ),
        (
            "{\"controls\": {\"steering\": \"he\u{1}ld\"}}",
            "controls.steering",
        ),
        (r#"{"controls": {"ste\ering": "held"}}"#, "controls"),
        (r#"{"controls": {'steering': "held"}}"#, "controls"),
    ] {
        let e = scenario_error(text);
        assert_eq!(e.field(), field, "{text}: {e}");
    }
    let mut bad_utf8 = br#"{"controls": {"steering": "held"}}"#.to_vec();
    bad_utf8[28] = 0xFF;
    let e = parse_scenario(&bad_utf8).unwrap_err();
    assert_eq!(
        e,
        json_error("controls.steering", "a string that is not valid UTF-8")
    );
    // A valid escape is valid JSON, but serde-json-core borrows a name as written, escape and
    // all, so it matches no accepted name (none has a backslash) and is refused as unknown.
    assert_eq!(
        scenario_error(r#"{"controls": {"steering": "\u0068eld"}}"#),
        Error::UnknownName {
            field: "controls.steering",
            accepted: "free, held, driven"
        }
    );
}

#[test]
fn nesting_deeper_than_the_bound_is_refused_without_recursion() {
    let inside = |depth: usize| {
        format!(
            r#"{{"vehicle": {{"preset": "d_class_sedan"}}, "x": {}{}}}"#,
            "[".repeat(depth),
            "]".repeat(depth)
        )
    };
    // The validator alone: depth counts the top object too.
    assert!(json::validate(inside(MAX_DEPTH - 1).as_bytes()).is_ok());
    let at = json::validate(inside(MAX_DEPTH).as_bytes()).unwrap_err();
    assert_eq!(at.reason, json::TOO_DEEP);
    // A million brackets: one pass, a fixed stack, an error, no overflow.
    let bomb = format!("{{\"median\": {}", "[".repeat(1_000_000));
    let e = scenario_error(&bomb);
    assert_eq!(e.field(), "median", "{e}");
    let bomb = "[".repeat(1_000_000);
    assert_eq!(
        json::validate(bomb.as_bytes()).unwrap_err(),
        json::Fault {
            offset: MAX_DEPTH,
            reason: json::TOO_DEEP
        }
    );
}

#[test]
fn structural_faults_name_the_object_they_are_in() {
    for (text, field, reason) in [
        (r#"{"median": {"slope": 4,}}"#, "median", "trailing comma"),
        (
            r#"{"median": {"slope" 4}}"#,
            "median.slope",
            "expected ':' after the key",
        ),
        (
            r#"{"median": {"slope": 4 "depth_m": 1}}"#,
            "median",
            "expected ',' or '}'",
        ),
        (
            r#"{"median": {slope: 4}}"#,
            "median",
            "expected a key (a string in double quotes)",
        ),
        (
            r#"{"impact": {"restitution": tru}}"#,
            "impact.restitution",
            "not a JSON value (true, false and null are the only words)",
        ),
    ] {
        assert_eq!(scenario_error(text), json_error(field, reason), "{text}");
    }
    assert_eq!(
        impact_error(r#"{"heading_deg": -20, "velocity_mps": [15.9, -5.8,]}"#),
        json_error("velocity_mps", "trailing comma"),
        "a fault inside an array names the array's field"
    );
}

#[test]
fn the_first_fault_in_the_text_is_the_one_reported() {
    // An unknown key before a malformed number: the key is reported.
    assert!(matches!(
        scenario_error(r#"{"bogus": 1, "median": {"slope": +1}}"#),
        Error::UnknownField { .. }
    ));
    // A malformed number before an unknown key: the number is reported.
    assert_eq!(
        scenario_error(r#"{"median": {"slope": +1}, "bogus": 1}"#),
        json_error("median.slope", json::NOT_A_NUMBER)
    );
    // A duplicate before trailing characters: the duplicate is reported.
    assert_eq!(
        scenario_error(r#"{"median": {}, "median": {}} x"#),
        Error::Duplicate { field: "median" }
    );
}
