//! Severity screening under rejection balancing (docs/dataset.md, "Class
//! balance"): a slot aiming at a class with a severity band only
//! simulates draws whose linear orbit-to-gap ratio ρ lies in the band, and
//! every row records ρ. Checked on the rows of a small rigid-ring dataset
//! against the bands of `tests/data/generate_small.toml` (`screened`), with
//! ρ recomputed independently from the row's own parameters through the
//! frequency-domain unbalance response.

use crate::common_generate;

use common_generate::{decoded, generate_ok, scratch, small_recipes, split_files};
use rubgen::model::rotor::Rotor;
use rubgen::solve::harmonic::{Unbalance, unbalance_response};

fn float(cell: &str) -> f64 {
    f64::from_bits(u64::from_str_radix(cell, 16).expect("a float cell"))
}

#[test]
fn screened_slots_simulate_only_draws_inside_their_severity_band() {
    let dir = scratch("balance-screened");
    let out = dir.join("ds");
    generate_ok(&small_recipes(), "screened", &out);
    let files: Vec<_> = ["train", "validation", "test"]
        .iter()
        .flat_map(|s| split_files(&out, s))
        .collect();
    let (names, rows) = decoded(&files);
    let col = |n: &str| {
        names
            .iter()
            .position(|c| c == n)
            .unwrap_or_else(|| panic!("{n}"))
    };
    let (target, rho) = (col("balance_target"), col("linear_orbit_gap_ratio"));
    let (speed, unbalance, clearance) = (col("speed_hz"), col("unbalance_kgm"), col("clearance_m"));
    // One row per kept slot (a slot whose candidates all breached the
    // casing is recorded as a failure instead); both targets must show.
    for t in ["no_rub", "partial_rub"] {
        assert!(rows.iter().any(|r| r[target] == t), "no {t} slot kept");
    }
    let rotor = Rotor::default_machine();
    let disk = rotor.disks[0].node;
    for row in &rows {
        let r = float(&row[rho]);
        let band = match row[target].as_str() {
            "no_rub" => [0.0, 0.9],
            "partial_rub" => [0.95, 1.3],
            other => panic!("unexpected target {other}"),
        };
        assert!(r >= band[0] && r < band[1], "{}: rho {r}", row[target]);
        // ρ from the row's parameters: concentric default rotor, so the
        // gap is the clearance.
        let u = Unbalance {
            node: disk,
            magnitude_kgm: float(&row[unbalance]),
            phase_rad: 0.0,
        };
        let orbit = unbalance_response(&rotor, &u, disk, &[float(&row[speed])]).unwrap()[0];
        let expected = orbit.major_semi_axis_m / float(&row[clearance]);
        assert!(
            (r - expected).abs() <= 1e-9 * expected,
            "rho {r} vs {expected}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
