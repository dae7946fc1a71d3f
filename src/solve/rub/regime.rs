//! The rub regime taxonomy and its thresholds, defined once here (the
//! dataset labels and the README use these).
//!
//! From the contact state over the analysis window:
//!
//! | regime | rule |
//! |---|---|
//! | `no_rub` | no sample in contact |
//! | `rub_dominated` | mean rub force ≥ [`RUB_DOMINATED_FORCE_RATIO`] × unbalance force |
//! | `full_annular_rub` | contact in ≥ [`FULL_ANNULAR_CONTACT_FRACTION`] of the samples |
//! | `partial_rub` | anything else in contact (intermittent rub, impacts) |
//!
//! The rules are applied in that order. They follow the paper's reading of
//! its cases (section 3.2): at 47 Hz a weak continuous rub with the rub force
//! far below the unbalance force; at 70 Hz intermittent contact; at 80 Hz
//! continuous contact with comparable forces; at 100 Hz the rub force above
//! the unbalance force.

use serde::Serialize;

/// Contact fraction at and above which the rub counts as continuous.
pub const FULL_ANNULAR_CONTACT_FRACTION: f64 = 0.99;
/// Mean rub force over unbalance force at and above which rub dominates.
pub const RUB_DOMINATED_FORCE_RATIO: f64 = 1.0;

/// A set of regimes: what a run is wanted for (see
/// [`crate::solve::rub::Integration::give_up_unless`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RegimeSet(u8);

impl RegimeSet {
    /// Every regime.
    pub const ALL: RegimeSet = RegimeSet(0b1111);

    /// The set of `regimes`.
    pub fn of(regimes: &[Regime]) -> Self {
        RegimeSet(regimes.iter().fold(0, |m, r| m | 1 << *r as u8))
    }

    /// Whether `r` is in the set.
    pub fn contains(self, r: Regime) -> bool {
        self.0 & 1 << r as u8 != 0
    }
}

/// What the analysis window has shown so far, for ruling regimes out
/// before it ends: a sample in contact rules out `no_rub`; more samples
/// out of contact than `1 − FULL_ANNULAR_CONTACT_FRACTION` of the longest
/// window the run can have rules out `full_annular_rub`. Nothing short of
/// the whole window rules out `partial_rub` or `rub_dominated`.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct WindowTally {
    in_contact: usize,
    out_of_contact: usize,
}

impl WindowTally {
    /// Count one window sample.
    pub(crate) fn push(&mut self, in_contact: bool) {
        if in_contact {
            self.in_contact += 1;
        } else {
            self.out_of_contact += 1;
        }
    }

    /// Whether every regime of `wanted` is ruled out, for a window of at
    /// most `max_samples` samples.
    pub(crate) fn rules_out(&self, wanted: RegimeSet, max_samples: f64) -> bool {
        let ruled_out = |r: Regime| match r {
            Regime::NoRub => self.in_contact > 0,
            Regime::FullAnnularRub => {
                self.out_of_contact as f64 > (1.0 - FULL_ANNULAR_CONTACT_FRACTION) * max_samples
            }
            Regime::PartialRub | Regime::RubDominated => false,
        };
        Regime::ALL
            .iter()
            .all(|&r| !wanted.contains(r) || ruled_out(r))
    }
}

/// The rub regime of a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Regime {
    /// No contact in the analysis window.
    NoRub,
    /// Intermittent contact.
    PartialRub,
    /// Continuous contact, unbalance still dominant.
    FullAnnularRub,
    /// Rub force above the unbalance force.
    RubDominated,
}

impl Regime {
    /// All regimes in code order (code = index).
    pub const ALL: [Regime; 4] = [
        Regime::NoRub,
        Regime::PartialRub,
        Regime::FullAnnularRub,
        Regime::RubDominated,
    ];

    /// Classify from the contact fraction and the mean rub/unbalance force ratio.
    pub fn classify(contact_fraction: f64, rub_to_unbalance_force_ratio: f64) -> Regime {
        if contact_fraction <= 0.0 {
            Regime::NoRub
        } else if rub_to_unbalance_force_ratio >= RUB_DOMINATED_FORCE_RATIO {
            Regime::RubDominated
        } else if contact_fraction >= FULL_ANNULAR_CONTACT_FRACTION {
            Regime::FullAnnularRub
        } else {
            Regime::PartialRub
        }
    }

    /// The label string (snake case), from the one list of class names,
    /// [`generators::defaults::REGIME_CLASSES`] (the recipe crate needs them
    /// too, and cannot depend on this one).
    pub const fn as_str(self) -> &'static str {
        generators::defaults::REGIME_CLASSES[self as usize]
    }

    /// Integer code (stable; the index in [`Regime::ALL`]).
    pub fn code(self) -> i64 {
        self as i64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regime_sets_hold_what_they_are_made_of() {
        let s = RegimeSet::of(&[Regime::NoRub, Regime::RubDominated]);
        assert!(s.contains(Regime::NoRub) && s.contains(Regime::RubDominated));
        assert!(!s.contains(Regime::PartialRub) && !s.contains(Regime::FullAnnularRub));
        assert!(Regime::ALL.iter().all(|&r| RegimeSet::ALL.contains(r)));
        assert_eq!(RegimeSet::of(&Regime::ALL), RegimeSet::ALL);
    }

    #[test]
    fn a_tally_rules_out_only_what_the_window_has_settled() {
        let mut t = WindowTally::default();
        let (no_rub, annular) = (
            RegimeSet::of(&[Regime::NoRub]),
            RegimeSet::of(&[Regime::FullAnnularRub]),
        );
        for _ in 0..10 {
            t.push(false);
        }
        // 10 samples out of contact: not yet 1 % of a 1000-sample window.
        assert!(!t.rules_out(no_rub, 1000.0) && !t.rules_out(annular, 1000.0));
        t.push(false);
        assert!(t.rules_out(annular, 1000.0) && !t.rules_out(no_rub, 1000.0));
        t.push(true);
        assert!(t.rules_out(
            RegimeSet::of(&[Regime::NoRub, Regime::FullAnnularRub]),
            1000.0
        ));
        assert!(!t.rules_out(RegimeSet::of(&[Regime::NoRub, Regime::PartialRub]), 1000.0));
        assert!(!t.rules_out(RegimeSet::ALL, 1000.0));
    }
}
