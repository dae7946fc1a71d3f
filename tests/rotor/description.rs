//! Reading rotor descriptions from TOML: the shipped example equals the
//! built-in default, and invalid descriptions are refused with a message
//! that names the key and the allowed range.

use rubgen::model::rotor::{Rotor, RotorError};

const EXAMPLE: &str = include_str!("../../examples/rotors/paper_default.toml");

#[test]
fn shipped_example_is_the_default_rotor() {
    let parsed = Rotor::from_toml_str(EXAMPLE, "paper_default.toml").unwrap();
    assert_eq!(parsed, Rotor::paper_default());
}

fn refused(text: &str) -> RotorError {
    Rotor::from_toml_str(text, "bad.toml").expect_err("should be refused")
}

fn edited(from: &str, to: &str) -> String {
    assert!(EXAMPLE.contains(from), "fixture text {from:?} missing");
    EXAMPLE.replacen(from, to, 1)
}

#[test]
fn negative_length_is_refused_with_key_and_range() {
    let e = refused(&edited("length_m = 0.2", "length_m = -0.2"));
    let msg = e.to_string();
    assert!(matches!(e, RotorError::InvalidParameter { .. }), "{e:?}");
    assert!(
        msg.contains("bad.toml")
            && msg.contains("elements[0].length_m")
            && msg.contains("-0.2")
            && msg.contains("> 0"),
        "{msg}"
    );
}

#[test]
fn zero_diameter_is_refused() {
    let msg = refused(&edited("outer_diameter_m = 0.07", "outer_diameter_m = 0.0")).to_string();
    assert!(
        msg.contains("elements[0].outer_diameter_m") && msg.contains("> 0"),
        "{msg}"
    );
}

#[test]
fn unknown_key_is_refused() {
    let e = refused(&edited("mass_kg = 38.5", "mass_kg = 38.5\nmas_kg = 1.0"));
    assert!(matches!(e, RotorError::Parse { .. }), "{e:?}");
    assert!(e.to_string().contains("mas_kg"), "{e}");
}

#[test]
fn bearing_at_missing_node_is_refused() {
    let text = EXAMPLE.replace("node = 3\n", "node = 7\n");
    let msg = refused(&text).to_string();
    assert!(
        msg.contains("bearings[1].node") && msg.contains("7") && msg.contains("0..=4"),
        "{msg}"
    );
}

#[test]
fn non_finite_and_out_of_range_values_are_refused() {
    for (from, to, key) in [
        (
            "poisson_ratio = 0.3",
            "poisson_ratio = 0.5",
            "material.poisson_ratio",
        ),
        ("mass_kg = 38.5", "mass_kg = nan", "disks[0].mass_kg"),
        (
            "cxx_ns_per_m = 1000.0",
            "cxx_ns_per_m = -1.0",
            "bearings[0].cxx_ns_per_m",
        ),
        ("radius_m = 0.19", "radius_m = inf", "disks[0].radius_m"),
    ] {
        let msg = refused(&edited(from, to)).to_string();
        assert!(msg.contains(key), "{to}: {msg}");
    }
}
