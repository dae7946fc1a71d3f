//! Bad input is refused with a typed error naming the parameter and its
//! allowed range (library), and with exit code 2 (CLI).

use rubgen::model::casing::params::parse_mesh_spec;
use rubgen::model::casing::{BoundaryCondition, CasingError, CasingModel, CasingParams};
use std::process::Command;

fn out_of_range_name(err: CasingError) -> &'static str {
    match err {
        CasingError::OutOfRange { name, .. } => name,
        other => panic!("expected OutOfRange, got {other:?}"),
    }
}

#[test]
fn non_positive_thickness_is_refused() {
    for t in [0.0, -0.001, f64::NAN] {
        let p = CasingParams {
            thickness_m: t,
            ..Default::default()
        };
        assert_eq!(out_of_range_name(p.validate().unwrap_err()), "thickness_m");
        assert!(CasingModel::new(&p).is_err());
    }
}

#[test]
fn thickness_not_below_radius_is_refused() {
    let p = CasingParams {
        thickness_m: 0.2,
        ..Default::default()
    };
    let err = p.validate().unwrap_err();
    assert!(err.to_string().contains("inner_radius_m = 0.2"), "{err}");
    assert_eq!(out_of_range_name(err), "thickness_m");
}

#[test]
fn fewer_than_eight_circumferential_elements_are_refused() {
    let p = CasingParams {
        circumferential_elements: 7,
        ..Default::default()
    };
    let err = p.validate().unwrap_err();
    assert!(err.to_string().contains("8..=4096"), "{err}");
    assert_eq!(out_of_range_name(err), "circumferential_elements");
    assert!(
        CasingParams {
            circumferential_elements: 8,
            ..Default::default()
        }
        .validate()
        .is_ok()
    );
}

#[test]
fn unknown_boundary_condition_is_refused() {
    let err = "pinned".parse::<BoundaryCondition>().unwrap_err();
    assert_eq!(
        err,
        CasingError::UnknownBoundaryCondition {
            value: "pinned".into()
        }
    );
    let err = CasingParams::from_toml_str("bc = \"pinned\"").unwrap_err();
    assert_eq!(
        err,
        CasingError::UnknownBoundaryCondition {
            value: "pinned".into()
        }
    );
}

#[test]
fn toml_round_trip_defaults_and_unknown_keys() {
    let p = CasingParams::from_toml_str("thickness_m = 0.006\nbc = \"clamped-clamped\"").unwrap();
    assert_eq!(p.thickness_m, 0.006);
    assert_eq!(p.bc, BoundaryCondition::ClampedClamped);
    assert_eq!(p.length_m, CasingParams::default().length_m);
    let back = CasingParams::from_toml_str(&toml::to_string(&p).unwrap()).unwrap();
    assert_eq!(back, p);
    let err = CasingParams::from_toml_str("thicknes_m = 0.006").unwrap_err();
    assert!(
        matches!(&err, CasingError::Toml { message } if message.contains("thicknes_m")),
        "{err}"
    );
    let err = CasingParams::from_toml_str("thickness_m = -1.0").unwrap_err();
    assert_eq!(out_of_range_name(err), "thickness_m");
}

#[test]
fn mesh_spec_parsing() {
    assert_eq!(parse_mesh_spec("10x64").unwrap(), (10, 64));
    assert!(matches!(
        parse_mesh_spec("10-64"),
        Err(CasingError::BadMeshSpec { .. })
    ));
}

/// CLI (`rubgen modes --casing`): each bad value exits with code 2 and names the flag, the value and
/// the allowed range.
#[test]
fn cli_bad_input_exits_with_code_2() {
    let cases: [(&[&str], &str); 5] = [
        (&["--casing-thickness-m", "-0.001"], "--casing-thickness-m"),
        (&["--casing-thickness-m", "0.25"], "inner_radius_m"),
        (&["--casing-mesh", "10x4"], "8..=4096"),
        (&["--casing-bc", "pinned"], "clamped-free"),
        (&["--casing-mesh", "ten"], "AXIALxCIRC"),
    ];
    for (args, needle) in cases {
        let out = Command::new(env!("CARGO_BIN_EXE_rubgen"))
            .args(["modes", "--casing"])
            .args(args)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains(needle), "{args:?}: {stderr}");
    }
}

/// CLI JSON: the lowest mode of the default casing, with (m, n) and the
/// parameters and mesh echoed.
#[test]
fn cli_json_lists_modes_parameters_and_mesh() {
    let out = Command::new(env!("CARGO_BIN_EXE_rubgen"))
        .args([
            "modes",
            "--casing",
            "--json",
            "--casing-modes",
            "3",
            "--casing-mesh",
            "10x64",
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let modes = v["casing_modes"].as_array().unwrap();
    assert_eq!(modes.len(), 3);
    assert!(modes[0]["freq_hz"].as_f64().unwrap() > 100.0);
    assert!(modes[0]["m"].as_u64().is_some() && modes[0]["n"].as_u64().is_some());
    assert_eq!(v["casing"]["bc"], "clamped-free");
    assert_eq!(v["mesh"]["circumferential_elements"], 64);
}

/// The rub ring may not sit on a supported end (its in-plane DOFs would be
/// fixed there).
#[test]
fn ring_on_a_supported_end_is_refused() {
    let at = |bc, f| {
        CasingParams {
            bc,
            ring_axial_fraction: f,
            ..Default::default()
        }
        .validate()
    };
    assert_eq!(
        out_of_range_name(at(BoundaryCondition::ClampedFree, 0.0).unwrap_err()),
        "ring_axial_fraction"
    );
    assert!(at(BoundaryCondition::ClampedFree, 1.0).is_ok());
    assert!(at(BoundaryCondition::ClampedClamped, 1.0).is_err());
    assert!(at(BoundaryCondition::Free, 0.0).is_ok());
}
