//! The class balance of a recipe: stratified speed/unbalance bins, or
//! rejection towards target regime classes.

use super::rules::{check, problem, show};
use crate::defaults::REGIME_CLASSES;
use crate::error::Problem;
use crate::recipe::{Balance, Recipe};

impl Recipe {
    pub(super) fn validate_balance(&self) -> Result<(), Problem> {
        match &self.balance {
            Balance::None => Ok(()),
            Balance::StratifiedSpeedUnbalance {
                speed_bins,
                unbalance_bins,
            } => {
                for (key, bins, d) in [
                    ("balance.speed_bins", *speed_bins, &self.operation.speed_hz),
                    (
                        "balance.unbalance_bins",
                        *unbalance_bins,
                        &self.operation.unbalance_kgm,
                    ),
                ] {
                    check((1..=1000).contains(&bins), || {
                        problem(key, bins.to_string(), "1 ..= 1000", "bins per axis")
                    })?;
                    check(bins == 1 || !d.is_fixed(), || {
                        problem(
                            key,
                            bins.to_string(),
                            "1 for a fixed parameter",
                            "a fixed parameter cannot be stratified",
                        )
                    })?;
                }
                Ok(())
            }
            Balance::Rejection {
                classes,
                max_attempts,
                severity_bands,
                screen_draws,
                .. // proposals: validated as recipes of their own at load
            } => {
                for (class, band) in severity_bands {
                    let key = format!("balance.severity_bands.{class}");
                    check(classes.contains(class), || {
                        problem(
                            &key,
                            show(class),
                            format!("one of the target classes {classes:?}"),
                            "a band for a class the recipe does not aim at",
                        )
                    })?;
                    let [lo, hi] = *band;
                    check(lo.is_finite() && hi.is_finite() && lo >= 0.0 && lo < hi, || {
                        problem(
                            &key,
                            format!("[{lo}, {hi}]"),
                            "[low, high] with 0 <= low < high, finite",
                            "a band of the linear orbit-to-gap ratio",
                        )
                    })?;
                }
                check(*screen_draws <= 100_000, || {
                    problem(
                        "balance.screen_draws",
                        screen_draws.to_string(),
                        "0 ..= 100000",
                        "draws pre-screening may discard per slot",
                    )
                })?;
                check(!classes.is_empty(), || {
                    problem(
                        "balance.classes",
                        "[]".into(),
                        format!("{REGIME_CLASSES:?}"),
                        "at least one target class",
                    )
                })?;
                for (i, c) in classes.iter().enumerate() {
                    check(
                        REGIME_CLASSES.contains(&c.as_str()) && !classes[..i].contains(c),
                        || {
                            problem(
                                &format!("balance.classes[{i}]"),
                                show(c),
                                format!("distinct values of {REGIME_CLASSES:?}"),
                                "an unknown or repeated regime label",
                            )
                        },
                    )?;
                }
                check((1..=1000).contains(max_attempts), || {
                    problem(
                        "balance.max_attempts",
                        max_attempts.to_string(),
                        "1 ..= 1000",
                        "candidates per slot",
                    )
                })
            }
        }
    }
}
