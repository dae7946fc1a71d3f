//! Candidate selection under rejection balancing, for a group of slots
//! filled together (docs/dataset.md, "Class balance").
//!
//! Each slot aims at a target class and simulates candidates (fresh
//! parameter draws of its own stream, pre-screened by its target's
//! severity band) until one lands in that class or its `max_attempts` are
//! spent (a candidate that can no longer be kept anywhere stops as soon as
//! its analysis window shows it, [`crate::solve::rub::Integration::give_up_unless`],
//! except a slot's last, which runs to the end to be its fallback). With
//! `balance.keep_any`, the slots of one group of
//! [`KEEP_ANY_GROUP_SLOTS`] consecutive global indices are filled together,
//! in rounds: every slot still open simulates one candidate; then, in slot
//! order, each hit fills its own slot and each miss fills the first open
//! slot of the group whose target it hit, if that target draws from the
//! same distribution as the miss's own ([`Balance::same_draws`]: no
//! proposal of its own and the same severity band). A miss nobody takes
//! stays its slot's fallback, kept (as a recorded miss) if nothing better
//! comes before the slot's attempts run out.
//!
//! Why this keeps rejection's distributions: within such a pool every
//! candidate is a draw from the same distribution, and which slot a
//! candidate fills depends on the labels of the round's candidates only,
//! never on their parameters. So the kept candidates of a class are, like
//! rejection's, draws from that distribution conditioned on the class.
//! Candidates of a target with a proposal or band of its own never move,
//! and a group of one slot (no two classes draw alike, or `keep_any` off)
//! is exactly per-slot rejection.
//!
//! A group is a pure function of (recipe, group): the rounds run in slot
//! order on one thread, so thread count, chunking and sharding cannot
//! change which candidate a slot keeps. A shard whose range cuts a group
//! simulates the whole group and keeps its own slots.
//!
//! [`KEEP_ANY_GROUP_SLOTS`]: generators::defaults::KEEP_ANY_GROUP_SLOTS

use super::failures::Failure;
use super::run_scenario::{
    Candidate, NOT_WANTED, RunContext, Simulator, draw_params, failure, run_candidate,
};
use super::scenario_build::{rub_scenario, with_ambient};
use super::severity::{in_band, linear_orbit_gap_ratio};
use super::split_plan::split_of;
use crate::solve::rub::{Regime, RegimeSet};
use generators::{Balance, Sampler, Split, rejection_target};
use std::ops::Range;

/// What one slot of a group ends with: `T` is what the caller made of the
/// kept candidate ([`select_group`]'s `finish`).
pub(super) struct Selection<T> {
    /// Slot index.
    pub index: u64,
    /// Its split.
    pub split: Split,
    /// The kept candidate, finished (None if every candidate failed).
    pub kept: Option<T>,
    /// Whether the kept candidate hit the slot's target (None without a
    /// target).
    pub target_met: Option<bool>,
    /// The slot's failed candidates.
    pub failures: Vec<Failure>,
    /// Candidates the slot simulated (kept here or elsewhere, or not).
    pub candidates: u32,
}

/// The global slots of the group holding slot `index`, for a recipe of
/// `scenarios` slots in groups of `group_slots`.
pub fn group_of(index: u64, group_slots: u64, scenarios: u64) -> Range<u64> {
    let g = group_slots.max(1);
    let start = index / g * g;
    start..(start + g).min(scenarios)
}

/// One slot's state through the rounds.
struct Slot<'c, T> {
    sel: Selection<T>,
    target: Option<&'c str>,
    band: Option<[f64; 2]>,
    proposal: Option<&'c Sampler<'c>>,
    /// Next parameter draw of the slot's stream.
    draw: u32,
    /// Draws pre-screening may still discard.
    screen_left: u32,
    /// The slot's latest successful miss that no other slot took.
    fallback: Option<Candidate>,
}

impl<'c, T> Slot<'c, T> {
    fn new(ctx: &'c RunContext, index: u64) -> Self {
        let target = rejection_target(&ctx.recipe.balance, index);
        let band = target.and_then(|t| ctx.recipe.balance.severity_band(t));
        Slot {
            sel: Selection {
                index,
                split: split_of(ctx.recipe, index),
                kept: None,
                target_met: None,
                failures: Vec::new(),
                candidates: 0,
            },
            target,
            band,
            proposal: target.and_then(|t| ctx.proposals.get(t)),
            draw: 0,
            screen_left: if band.is_some() {
                ctx.recipe.balance.screen_draws()
            } else {
                0
            },
            fallback: None,
        }
    }

    fn open(&self, attempts: u32) -> bool {
        self.sel.kept.is_none() && self.sel.candidates < attempts
    }

    /// Draws (past pre-screening) and simulates the slot's next candidate;
    /// a failed one is recorded and gives None, and so does one stopped
    /// because its window ruled out every class in `wanted` (only asked
    /// for when the slot has attempts left after this one, so that the
    /// slot's last candidate always runs to the end as its fallback).
    fn next_candidate(
        &mut self,
        ctx: &RunContext,
        sim: Simulator,
        wanted: RegimeSet,
        attempts: u32,
    ) -> Option<Candidate> {
        let index = self.sel.index;
        loop {
            let params = draw_params(ctx, self.proposal, index, self.draw);
            self.draw += 1;
            let scenario = rub_scenario(&params, ctx.recipe, &ctx.extent);
            let severity = linear_orbit_gap_ratio(&scenario).unwrap_or(f64::NAN);
            if let Some(b) = self.band
                && self.screen_left > 0
                && !in_band(severity, b)
            {
                self.screen_left -= 1;
                continue;
            }
            self.sel.candidates += 1;
            let mut scenario = with_ambient(scenario, &params, ctx.recipe);
            if self.sel.candidates < attempts {
                scenario.integration.give_up_unless = wanted;
            }
            return match run_candidate(sim, &scenario) {
                Ok(run) => Some(Candidate {
                    measurement: ctx.sampler.measurement(index, params.attempt),
                    source_slot: index,
                    params,
                    run,
                    severity,
                }),
                Err((NOT_WANTED, _)) => None,
                Err((kind, reason)) => {
                    let f = failure(&params, self.sel.split, kind, reason);
                    self.sel.failures.push(f);
                    None
                }
            };
        }
    }

    fn hit_by(&self, c: &Candidate) -> bool {
        self.target.is_none_or(|t| t == c.run.truth.regime.as_str())
    }

    /// Keeps `c`, finished by `finish` at once (so that its run is not
    /// held while the group goes on): a candidate of this slot's own stream
    /// as it is, one of another slot's under this slot's identity
    /// (scenario index, split, target, measurement), its parameters and run
    /// untouched.
    fn keep(
        &mut self,
        ctx: &RunContext,
        mut c: Candidate,
        target_met: bool,
        finish: &mut impl FnMut(Candidate, Split) -> T,
    ) {
        let index = self.sel.index;
        if c.source_slot != index {
            c.params.scenario_index = index;
            c.params.group_id = index;
            c.params.balance_target = self.target.map(str::to_string);
            c.measurement = ctx.sampler.measurement(index, c.params.attempt);
        }
        self.sel.target_met = self.target.map(|_| target_met);
        self.sel.kept = Some(finish(c, self.sel.split));
    }
}

/// The classes a candidate of slot `k` can be kept in, at the start of a
/// round: its own target, and the targets of the open slots that draw
/// alike (every regime when the slot has no target, or one that is not a
/// regime).
fn wanted_by<T>(balance: &Balance, slots: &[Slot<T>], k: usize) -> RegimeSet {
    let regime = |t: &str| Regime::ALL.into_iter().find(|r| r.as_str() == t);
    let Some(own) = slots[k].target else {
        return RegimeSet::ALL;
    };
    let mut wanted = Vec::new();
    for t in slots
        .iter()
        .filter(|s| s.sel.kept.is_none())
        .filter_map(|s| s.target)
        .filter(|t| balance.same_draws(own, t))
        .chain([own])
    {
        match regime(t) {
            Some(r) => wanted.push(r),
            None => return RegimeSet::ALL,
        }
    }
    RegimeSet::of(&wanted)
}

/// Candidates per slot the recipe allows.
fn attempts_of(balance: &Balance) -> u32 {
    match balance {
        Balance::Rejection { max_attempts, .. } => (*max_attempts).max(1),
        _ => 1,
    }
}

/// Selects the kept candidate of every slot of `group` (see the module
/// docs), in slot order; `finish(candidate, split)` turns each kept
/// candidate into what the caller keeps, as soon as it is kept.
pub(super) fn select_group<T>(
    ctx: &RunContext,
    group: Range<u64>,
    sim: Simulator,
    mut finish: impl FnMut(Candidate, Split) -> T,
) -> Vec<Selection<T>> {
    let balance = &ctx.recipe.balance;
    let attempts = attempts_of(balance);
    let mut slots: Vec<Slot<T>> = group.map(|i| Slot::new(ctx, i)).collect();
    while slots.iter().any(|s| s.open(attempts)) {
        let wanted: Vec<RegimeSet> = (0..slots.len())
            .map(|k| wanted_by(balance, &slots, k))
            .collect();
        // Hits are kept (and finished) at once: each fills its own slot
        // whatever the round's other candidates do, and its run is not
        // held while the round goes on. Misses wait for the round's end.
        let mut misses = Vec::new();
        for (k, s) in slots.iter_mut().enumerate() {
            if s.open(attempts)
                && let Some(c) = s.next_candidate(ctx, sim, wanted[k], attempts)
            {
                if s.hit_by(&c) {
                    s.keep(ctx, c, true, &mut finish);
                } else {
                    misses.push((k, c));
                }
            }
        }
        for (k, c) in misses {
            let regime = c.run.truth.regime.as_str();
            let own = slots[k].target.unwrap_or(regime);
            let taker = balance
                .same_draws(own, regime)
                .then(|| {
                    slots
                        .iter()
                        .position(|s| s.sel.kept.is_none() && s.target == Some(regime))
                })
                .flatten();
            match taker {
                Some(j) => slots[j].keep(ctx, c, true, &mut finish),
                None => slots[k].fallback = Some(c),
            }
        }
    }
    slots
        .into_iter()
        .map(|mut s| {
            if s.sel.kept.is_none()
                && let Some(c) = s.fallback.take()
            {
                let met = s.hit_by(&c);
                s.keep(ctx, c, met, &mut finish);
            }
            s.sel
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn groups_follow_global_boundaries_and_stop_at_the_last_slot() {
        assert_eq!(group_of(0, 16, 100), 0..16);
        assert_eq!(group_of(17, 16, 100), 16..32);
        assert_eq!(group_of(99, 16, 100), 96..100);
        assert_eq!(group_of(5, 1, 100), 5..6);
    }
}
