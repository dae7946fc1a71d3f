//! The sensors' absolute noise floor, end to end: a casing out of contact
//! reads its floor instead of a constant, so its indicators are never
//! null in `no_rub` rows (they were in almost all of them, which gave the
//! class away), and what it reads is the floor's RMS.

use crate::common_generate;
use common_generate::*;
use generators::defaults::{ACCELERATION_FLOOR_RMS_M_PER_S2, DISPLACEMENT_FLOOR_RMS_M};
use std::path::Path;

/// The features rows of every split of `dir`, as (column names, rows of
/// text cells; floats as the hex of their bits, `null` for a null).
fn rows(dir: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let files: Vec<_> = ["train", "validation", "test"]
        .iter()
        .flat_map(|s| split_files(dir, s))
        .collect();
    decoded(&files)
}

fn float(cell: &str) -> f64 {
    f64::from_bits(u64::from_str_radix(cell, 16).unwrap_or_else(|_| panic!("not a float: {cell}")))
}

/// Generates `recipe` of `file` into a fresh directory and checks: the
/// floor columns hold the defaults; no casing indicator is null in any
/// row; in rows whose whole record is `no_rub` the casing RMS is the
/// floor's. Returns the number of `no_rub` rows and, per row of a
/// `no_rub` record, (model, casing RMS / floor).
fn check(
    name: &str,
    file: &Path,
    recipe: &str,
    window_samples: f64,
) -> (usize, Vec<(String, f64)>) {
    let d = scratch(name);
    let out = d.join("data");
    generate_ok(file, recipe, &out);
    let (names, rows) = rows(&out);
    let at = |n: &str| {
        names
            .iter()
            .position(|c| c == n)
            .unwrap_or_else(|| panic!("no column {n}"))
    };
    let (disk_floor, casing_floor) = (at("disk_floor_rms_m"), at("casing_floor_rms_m_per_s2"));
    let (regime, scenario_regime, model) = (at("regime"), at("scenario_regime"), at("model"));
    let rms = at("casing_node00_rms_m_per_s2");
    let casing: Vec<usize> = (0..names.len())
        .filter(|&i| names[i].starts_with("casing_node"))
        .collect();
    assert_eq!(casing.len(), 38, "{names:?}");
    let mut ratios = Vec::new();
    let mut no_rub = 0;
    for r in &rows {
        assert_eq!(float(&r[disk_floor]), DISPLACEMENT_FLOOR_RMS_M);
        assert_eq!(float(&r[casing_floor]), ACCELERATION_FLOOR_RMS_M_PER_S2);
        let nulls: Vec<&str> = casing
            .iter()
            .filter(|&&i| r[i] == "null")
            .map(|&i| names[i].as_str())
            .collect();
        assert!(nulls.is_empty(), "{} row with null {nulls:?}", r[regime]);
        if r[regime] == "no_rub" {
            no_rub += 1;
        }
        if r[scenario_regime] == "no_rub" {
            let q = float(&r[rms]) / ACCELERATION_FLOOR_RMS_M_PER_S2;
            ratios.push((r[model].clone(), q));
        }
    }
    // The RMS of N Gaussian samples has relative sd 1/√(2N); 5 sd.
    let tol = 5.0 / (2.0 * window_samples).sqrt();
    for (m, q) in &ratios {
        assert!(
            (q - 1.0).abs() < tol,
            "{m}: casing RMS / floor {q}, tolerance {tol}"
        );
    }
    std::fs::remove_dir_all(&d).unwrap();
    (no_rub, ratios)
}

/// `small`: 36 rigid-ring scenarios, most of them out of contact (before
/// the floor, 58 of their 59 `no_rub` windows had null casing indicators).
#[test]
fn a_still_rigid_ring_casing_reads_its_floor() {
    // 0.25 s windows at 2500 Hz.
    let (no_rub, ratios) = check("floor-small", &small_recipes(), "small", 625.0);
    assert!(no_rub >= 40, "only {no_rub} no_rub rows");
    assert!(ratios.len() >= 40, "only {} no_rub records", ratios.len());
    let worst = ratios
        .iter()
        .map(|(_, q)| (q - 1.0).abs())
        .fold(0.0, f64::max);
    println!(
        "{} no_rub records: casing RMS within {worst:.3} of the floor",
        ratios.len()
    );
}

/// `fixtures`: rigid ring and flexible casing (scenario 1 is a flexible
/// one that never touches).
#[test]
fn a_still_flexible_casing_reads_its_floor_too() {
    // 0.5 s windows at 2500 Hz.
    let (no_rub, ratios) = check("floor-fixtures", &datasets_toml(), "fixtures", 1250.0);
    assert!(no_rub >= 4 && ratios.len() >= 4, "{no_rub} {ratios:?}");
    assert!(ratios.iter().any(|(m, _)| m == "flexible"), "{ratios:?}");
}
