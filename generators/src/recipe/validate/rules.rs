//! The building blocks of the recipe rules: ranges with open or closed
//! ends, and refusals that name the key, the value, the allowed range and
//! the reason.

use crate::distribution::Distribution;
use crate::error::Problem;
use serde::Serialize;

/// Relative tolerance for "integer" ratios (decimation factor, window
/// samples) and for the split fractions' sum.
pub(super) const RATIO_TOL: f64 = 1e-9;

/// An interval with open/closed ends, shown as e.g. `(0, ∞)` or `[0, 1)`.
#[derive(Debug, Clone, Copy)]
pub(super) struct Range {
    lo: f64,
    lo_closed: bool,
    hi: f64,
    hi_closed: bool,
}

pub(super) const POSITIVE: Range = Range {
    lo: 0.0,
    lo_closed: false,
    hi: f64::INFINITY,
    hi_closed: false,
};
pub(super) const NON_NEGATIVE: Range = Range {
    lo: 0.0,
    lo_closed: true,
    hi: f64::INFINITY,
    hi_closed: false,
};
pub(super) const ANY: Range = Range {
    lo: f64::NEG_INFINITY,
    lo_closed: false,
    hi: f64::INFINITY,
    hi_closed: false,
};

impl Range {
    pub(super) fn contains(&self, x: f64) -> bool {
        let above = if self.lo_closed {
            x >= self.lo
        } else {
            x > self.lo
        };
        let below = if self.hi_closed {
            x <= self.hi
        } else {
            x < self.hi
        };
        x.is_finite() && above && below
    }

    pub(super) fn show(&self) -> String {
        let num = |x: f64| {
            if x.is_infinite() {
                if x > 0.0 {
                    "∞".into()
                } else {
                    "−∞".into()
                }
            } else {
                format!("{x}")
            }
        };
        format!(
            "{}{}, {}{} (finite)",
            if self.lo_closed { "[" } else { "(" },
            num(self.lo),
            num(self.hi),
            if self.hi_closed { "]" } else { ")" }
        )
    }
}

pub(super) fn range(lo: f64, lo_closed: bool, hi: f64, hi_closed: bool) -> Range {
    Range {
        lo,
        lo_closed,
        hi,
        hi_closed,
    }
}

/// TOML text of a value (for messages).
pub(super) fn show<T: Serialize + ?Sized>(v: &T) -> String {
    toml::Value::try_from(v).map_or_else(|_| "?".to_string(), |v| v.to_string())
}

pub(super) fn problem(
    key: &str,
    value: String,
    allowed: impl Into<String>,
    reason: impl Into<String>,
) -> Problem {
    Problem {
        key: key.to_string(),
        value,
        allowed: allowed.into(),
        reason: reason.into(),
    }
}

pub(super) fn check(ok: bool, p: impl FnOnce() -> Problem) -> Result<(), Problem> {
    if ok { Ok(()) } else { Err(p()) }
}

/// A scalar in a range.
pub(super) fn scalar(key: &str, x: f64, r: Range, reason: &str) -> Result<(), Problem> {
    check(r.contains(x), || problem(key, show(&x), r.show(), reason))
}

/// A distribution: well-formed, and its whole support inside `r`.
pub(super) fn dist(key: &str, d: &Distribution, r: Range, reason: &str) -> Result<(), Problem> {
    if let Some((what, allowed)) = d.shape_problem() {
        return Err(problem(key, show(d), allowed, what));
    }
    let (lo, hi) = d.support();
    check(r.contains(lo) && r.contains(hi), || {
        problem(
            key,
            show(d),
            r.show(),
            if lo == hi {
                format!("outside the allowed range: {reason}")
            } else {
                format!("the support [{lo}, {hi}] leaves the allowed range: {reason}")
            },
        )
    })
}
