//! The indicator benchmark's metrics against hand-checked values, the
//! known values for separable and identical distributions, brute-force
//! pair counts (property tests), and the noise-level grouping.

use crate::common_bench;
use common_bench::brute_auc;
use proptest::prelude::*;
use rubgen::indicator_bench::noise_level::{combined_snr_db, noise_levels};
use rubgen::indicator_bench::{
    Direction, SortedScores, Undefined, best_balanced_accuracy, roc_auc,
};

/// Positives {0.8, 0.5, 0.3}, negatives {0.5, 0.2, 0.1, 0.4}: one tie
/// across the classes at 0.5.
///
/// By pairs (12 of them): 0.8 beats all 4 negatives (4); 0.5 beats 0.2,
/// 0.1, 0.4 and ties 0.5 (3 + ½); 0.3 beats 0.2 and 0.1 (2). U = 9.5,
/// AUC = 9.5 / 12 = 19/24 = 0.791666…
///
/// By ranks: ascending 0.1 N (1), 0.2 N (2), 0.3 P (3), 0.4 N (4),
/// 0.5 P and 0.5 N (ranks 5 and 6, midrank 5.5 each), 0.8 P (7).
/// R₊ = 3 + 5.5 + 7 = 15.5, U = R₊ − 3·4/2 = 9.5: the same.
///
/// Balanced accuracy, "positive if score > t", at each cut:
/// t = 0.15: TPR 3/3, TNR 1/4 → 0.625; t = 0.25: 3/3, 2/4 → 0.75;
/// t = 0.35: 2/3, 2/4 → 0.583; t = 0.45: 2/3, 3/4 → 0.708;
/// t = 0.65: 1/3, 4/4 → 0.667. "Below t" gives 1 minus these (best 0.417).
/// Best: 0.75 at t = 0.25, direction higher, TPR 1, TNR 0.5.
const HAND_SCORES: [f64; 7] = [0.8, 0.5, 0.3, 0.5, 0.2, 0.1, 0.4];
const HAND_LABELS: [bool; 7] = [true, true, true, false, false, false, false];

#[test]
fn auc_of_the_hand_checked_example() {
    let a = roc_auc(&HAND_SCORES, &HAND_LABELS).unwrap();
    assert!((a.auc - 19.0 / 24.0).abs() < 1e-15, "{}", a.auc);
    assert_eq!(a.direction, Direction::Higher);
    assert_eq!(a.oriented, a.auc);
    // Negated scores: the complement, direction lower, same separation.
    let neg: Vec<f64> = HAND_SCORES.iter().map(|x| -x).collect();
    let b = roc_auc(&neg, &HAND_LABELS).unwrap();
    assert!((b.auc - 5.0 / 24.0).abs() < 1e-15, "{}", b.auc);
    assert_eq!(b.direction, Direction::Lower);
    assert!((b.oriented - 19.0 / 24.0).abs() < 1e-15);
}

#[test]
fn balanced_accuracy_of_the_hand_checked_example() {
    let b = best_balanced_accuracy(&HAND_SCORES, &HAND_LABELS).unwrap();
    assert_eq!(b.balanced_accuracy, 0.75);
    assert!((b.threshold - 0.25).abs() < 1e-15, "{}", b.threshold);
    assert_eq!(b.direction, Direction::Higher);
    assert_eq!((b.tpr, b.tnr), (1.0, 0.5));
}

#[test]
fn separable_classes_give_one_or_zero() {
    let s = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0];
    let up = [false, false, false, true, true, true];
    let down = [true, true, true, false, false, false];
    let a = roc_auc(&s, &up).unwrap();
    assert_eq!(
        (a.auc, a.oriented, a.direction),
        (1.0, 1.0, Direction::Higher)
    );
    let a = roc_auc(&s, &down).unwrap();
    assert_eq!(
        (a.auc, a.oriented, a.direction),
        (0.0, 1.0, Direction::Lower)
    );
    for (labels, dir) in [(up, Direction::Higher), (down, Direction::Lower)] {
        let b = best_balanced_accuracy(&s, &labels).unwrap();
        assert_eq!(
            (b.balanced_accuracy, b.threshold, b.direction, b.tpr, b.tnr),
            (1.0, 2.5, dir, 1.0, 1.0)
        );
    }
}

#[test]
fn identical_multisets_give_exactly_one_half() {
    // Both classes {1, 2, 2, 3, 7}, in mixed order.
    let s = [2.0, 1.0, 7.0, 2.0, 3.0, 3.0, 2.0, 7.0, 1.0, 2.0];
    let l = [
        true, false, true, false, true, false, true, false, true, false,
    ];
    let a = roc_auc(&s, &l).unwrap();
    assert_eq!(a.auc, 0.5);
    assert_eq!(a.direction, Direction::Higher);
    // Every cut catches the same share of both classes: BA = 0.5 exactly.
    let b = best_balanced_accuracy(&s, &l).unwrap();
    assert_eq!(b.balanced_accuracy, 0.5);
    assert_eq!(b.tpr + b.tnr, 1.0);
}

#[test]
fn all_tied_across_classes_except_one_value() {
    // Positives {1, 1}, negatives {1, 2}: pairs 1–1 tie (½ each, 2 pairs),
    // 1 < 2 (0, 2 pairs): AUC = 1/4.
    let a = roc_auc(&[1.0, 1.0, 1.0, 2.0], &[true, true, false, false]).unwrap();
    assert_eq!(a.auc, 0.25);
    assert_eq!((a.oriented, a.direction), (0.75, Direction::Lower));
    // Best rule "below 1.5": TPR 1, TNR 1/2 → 0.75.
    let b = best_balanced_accuracy(&[1.0, 1.0, 1.0, 2.0], &[true, true, false, false]).unwrap();
    assert_eq!(
        (b.balanced_accuracy, b.threshold, b.direction),
        (0.75, 1.5, Direction::Lower)
    );
}

#[test]
fn undefined_cases_are_reported_not_nan() {
    assert_eq!(
        roc_auc(&[1.0, 2.0], &[false, false]),
        Err(Undefined::NoPositives)
    );
    assert_eq!(
        roc_auc(&[1.0, 2.0], &[true, true]),
        Err(Undefined::NoNegatives)
    );
    assert_eq!(
        roc_auc(&[3.0, 3.0, 3.0], &[true, false, true]),
        Err(Undefined::Constant)
    );
    assert_eq!(
        best_balanced_accuracy(&[3.0, 3.0], &[true, false]),
        Err(Undefined::Constant)
    );
    // Non-finite scores only: nothing left in either class.
    assert_eq!(
        roc_auc(&[f64::NAN, f64::INFINITY], &[true, false]),
        Err(Undefined::NoPositives)
    );
    assert_eq!(roc_auc(&[], &[]), Err(Undefined::NoPositives));
}

#[test]
fn nulls_and_non_finite_values_are_excluded_and_counted() {
    let s = SortedScores::new([
        (Some(0.3), true),
        (None, true),
        (Some(f64::NAN), false),
        (Some(0.1), false),
        (Some(f64::NEG_INFINITY), true),
        (Some(0.2), false),
    ]);
    assert_eq!((s.n_pos, s.n_neg, s.n_excluded), (1, 2, 3));
    // What is left is separable.
    let a = rubgen::indicator_bench::auc::auc_of_sorted(&s).unwrap();
    assert_eq!(a.auc, 1.0);
}

#[test]
fn extreme_scores_give_a_finite_threshold() {
    let b = best_balanced_accuracy(&[-f64::MAX, f64::MAX], &[false, true]).unwrap();
    assert_eq!((b.balanced_accuracy, b.threshold), (1.0, 0.0));
}

/// The best (TPR + TNR)/2 over the rules "> t" and "< t" for t halfway
/// between every pair of consecutive distinct scores.
fn brute_ba(s: &[f64], l: &[bool]) -> f64 {
    let mut d: Vec<f64> = s.to_vec();
    d.sort_by(f64::total_cmp);
    d.dedup();
    let (p, n) = (
        l.iter().filter(|x| **x).count() as f64,
        l.iter().filter(|x| !**x).count() as f64,
    );
    let mut best: f64 = 0.0;
    for w in d.windows(2) {
        let t = (w[0] + w[1]) / 2.0;
        let tp = s.iter().zip(l).filter(|(x, y)| **y && **x > t).count() as f64;
        let tn = s.iter().zip(l).filter(|(x, y)| !**y && **x < t).count() as f64;
        let ba = (tp / p + tn / n) / 2.0;
        best = best.max(ba).max(1.0 - ba);
    }
    best
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    /// AUC(s) = 1 − AUC(−s), AUC ∈ [0, 1], equal to the pair count;
    /// the best balanced accuracy ∈ [0.5, 1], the same for −s, equal to
    /// the brute-force sweep. Small integer scores force many ties.
    #[test]
    fn auc_symmetry_range_and_pair_count(
        data in prop::collection::vec((-5i32..5, any::<bool>()), 2..60),
        scale in 0.001f64..1000.0,
    ) {
        let s: Vec<f64> = data.iter().map(|(x, _)| f64::from(*x) * scale).collect();
        let l: Vec<bool> = data.iter().map(|(_, y)| *y).collect();
        let neg: Vec<f64> = s.iter().map(|x| -x).collect();
        match roc_auc(&s, &l) {
            Ok(a) => {
                let b = roc_auc(&neg, &l).unwrap();
                prop_assert!((0.0..=1.0).contains(&a.auc));
                prop_assert!((a.auc - (1.0 - b.auc)).abs() <= 1e-12, "{} vs 1 - {}", a.auc, b.auc);
                prop_assert!((a.auc - brute_auc(&s, &l)).abs() <= 1e-12);
                prop_assert_eq!(a.oriented, a.auc.max(1.0 - a.auc));
                let ba = best_balanced_accuracy(&s, &l).unwrap();
                let bb = best_balanced_accuracy(&neg, &l).unwrap();
                prop_assert!((0.5..=1.0).contains(&ba.balanced_accuracy));
                prop_assert!((ba.balanced_accuracy - bb.balanced_accuracy).abs() <= 1e-12);
                prop_assert!((ba.balanced_accuracy - brute_ba(&s, &l)).abs() <= 1e-12);
                prop_assert!((ba.balanced_accuracy - (ba.tpr + ba.tnr) / 2.0).abs() <= 1e-12);
            }
            Err(u) => {
                let pos = l.iter().filter(|x| **x).count();
                let distinct = s.iter().any(|x| *x != s[0]);
                let expected = if pos == 0 {
                    Undefined::NoPositives
                } else if pos == l.len() {
                    Undefined::NoNegatives
                } else {
                    prop_assert!(!distinct);
                    Undefined::Constant
                };
                prop_assert_eq!(u, expected);
            }
        }
    }
}

#[test]
fn white_and_pink_snrs_combine_as_noise_powers() {
    assert_eq!(combined_snr_db(30.0, f64::INFINITY), 30.0);
    assert_eq!(combined_snr_db(f64::INFINITY, 25.0), 25.0);
    assert_eq!(combined_snr_db(f64::INFINITY, f64::INFINITY), f64::INFINITY);
    // Equal powers: twice the noise, 10 log10 2 = 3.0103 dB lower.
    let two = combined_snr_db(30.0, 30.0);
    assert!((two - (30.0 - 10.0 * 2f64.log10())).abs() < 1e-12, "{two}");
    // 20 dB white and 30 dB pink: noise power 0.01 + 0.001 of the signal.
    assert!((combined_snr_db(20.0, 30.0) + 10.0 * 0.011f64.log10()).abs() < 1e-12);
}

#[test]
fn few_snr_values_are_levels_many_are_binned() {
    let l = noise_levels(&[30.0, 10.0, 30.0, f64::INFINITY, 10.0], 10.0);
    let labels: Vec<&str> = l.levels.iter().map(|x| x.label.as_str()).collect();
    assert_eq!(labels, ["10 dB", "30 dB", "noise off"]);
    assert_eq!(l.of_row, [1, 0, 1, 2, 0]);

    // Nine distinct values: binned by 10 dB, [10, 20), [20, 30), [30, 40).
    let snr = [10.0, 12.5, 19.9, 20.0, 21.0, 25.0, 29.99, 30.0, 39.0];
    let l = noise_levels(&snr, 10.0);
    let labels: Vec<&str> = l.levels.iter().map(|x| x.label.as_str()).collect();
    assert_eq!(labels, ["[10, 20) dB", "[20, 30) dB", "[30, 40) dB"]);
    assert_eq!(l.of_row, [0, 0, 0, 1, 1, 1, 1, 2, 2]);
    assert_eq!(
        (l.levels[1].snr_db, l.levels[1].low_db, l.levels[1].high_db),
        (25.0, 20.0, 30.0)
    );
}
