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
