//! Runs the slots of a shard's chunks on the thread pool without a barrier
//! between chunks, one task per group of slots filled together
//! ([`super::slot_group`]; one slot per group unless the recipe keeps
//! misses for other slots).
//!
//! Running one chunk at a time leaves a core idle at the end of every chunk
//! while the chunk's slowest slot finishes (a flexible-casing slot with
//! rejected candidates can take seconds). Here slots are spawned in order
//! (FIFO) across chunk boundaries, and a chunk is handed over, on the
//! calling thread, as soon as its last slot is in. At most `window` slots
//! are spawned and not yet handed over, which bounds the results held in
//! memory whatever the number of slots. The results of a slot do not depend
//! on which thread ran it or when, so the output is the same as chunk by
//! chunk.

use super::run_scenario::{RunContext, SlotResult, run_group};
use super::slot_group::group_of;
use features::FeatureExtractor;
use std::collections::BTreeMap;
use std::ops::Range;
use std::sync::{Mutex, mpsc};

/// A finished group: (position of its chunk in the plan, the results of
/// its slots in the chunk).
type Finished = (usize, Vec<SlotResult>);

/// The chunks whose slots are running or waiting for the rest of their chunk.
struct Pending<'a> {
    chunks: &'a [(u64, Range<u64>)],
    /// Per chunk position: its slots' results so far, in slot order.
    slots: BTreeMap<usize, Vec<Option<SlotResult>>>,
    /// Slots spawned and not yet handed over.
    held: usize,
}

impl Pending<'_> {
    /// Waits for one group; hands its chunk to `done` if that completes it.
    fn receive<E>(
        &mut self,
        rx: &mpsc::Receiver<Finished>,
        done: &mut impl FnMut(u64, Range<u64>, Vec<SlotResult>) -> Result<(), E>,
    ) -> Result<(), E> {
        let (pos, results) = rx.recv().expect("every spawned group sends its results");
        let (chunk, range) = &self.chunks[pos];
        let slots = self
            .slots
            .get_mut(&pos)
            .expect("a spawned chunk is pending");
        for result in results {
            let k = (result.index - range.start) as usize;
            slots[k] = Some(result);
        }
        if slots.iter().all(Option::is_some) {
            let results: Vec<SlotResult> = self
                .slots
                .remove(&pos)
                .expect("present")
                .into_iter()
                .flatten()
                .collect();
            self.held -= results.len();
            done(*chunk, range.clone(), results)?;
        }
        Ok(())
    }
}

/// The groups of slots overlapping `range`, each clipped to the recipe.
fn groups_in(ctx: &RunContext, range: &Range<u64>) -> Vec<Range<u64>> {
    let (g, n) = (ctx.recipe.balance.group_slots(), ctx.recipe.scenarios);
    let mut groups: Vec<Range<u64>> = Vec::new();
    let mut i = range.start;
    while i < range.end {
        let group = group_of(i, g, n);
        i = group.end;
        groups.push(group);
    }
    groups
}

/// Runs the slots of `chunks` ((chunk number, slot indices), in order) on
/// `pool` and calls `done(chunk, indices, results)` on this thread for each
/// chunk once all its slots have finished, results in slot order. At most
/// `window` slots (at least the largest chunk) are spawned and not yet
/// handed over. The first error of `done` stops the spawning; it is
/// returned once the slots already running have finished.
pub fn run_chunks<E>(
    ctx: &RunContext,
    pool: &rayon::ThreadPool,
    chunks: &[(u64, Range<u64>)],
    window: usize,
    progress: &(dyn Fn(u64) + Sync),
    mut done: impl FnMut(u64, Range<u64>, Vec<SlotResult>) -> Result<(), E>,
) -> Result<(), E> {
    let largest = chunks.iter().map(|(_, r)| r.end - r.start).max();
    let window = window.max(largest.unwrap_or(0) as usize);
    // One extractor (FFT plan caches) per worker thread.
    let extractors: Vec<Mutex<FeatureExtractor>> = (0..pool.current_num_threads())
        .map(|_| Mutex::new(FeatureExtractor::new()))
        .collect();
    let (tx, rx) = mpsc::channel::<Finished>();
    let mut pending = Pending {
        chunks,
        slots: BTreeMap::new(),
        held: 0,
    };
    let mut outcome = Ok(());
    pool.in_place_scope_fifo(|scope| {
        'spawn: for (pos, (_, range)) in chunks.iter().enumerate() {
            let n = (range.end - range.start) as usize;
            pending.slots.insert(pos, (0..n).map(|_| None).collect());
            for group in groups_in(ctx, range) {
                let here = group.start.max(range.start)..group.end.min(range.end);
                while pending.held >= window {
                    outcome = pending.receive(&rx, &mut done);
                    if outcome.is_err() {
                        break 'spawn;
                    }
                }
                pending.held += (here.end - here.start) as usize;
                let (tx, extractors) = (tx.clone(), &extractors);
                scope.spawn_fifo(move |_| {
                    let worker = rayon::current_thread_index().unwrap_or(0);
                    let mut ex = extractors[worker % extractors.len()]
                        .lock()
                        .unwrap_or_else(|poisoned| poisoned.into_inner());
                    let results: Vec<SlotResult> = run_group(ctx, group, &mut ex)
                        .into_iter()
                        .filter(|r| here.contains(&r.index))
                        .collect();
                    progress(results.len() as u64);
                    // The receiver outlives the scope; a send cannot fail.
                    let _ = tx.send((pos, results));
                });
            }
        }
        while outcome.is_ok() && !pending.slots.is_empty() {
            outcome = pending.receive(&rx, &mut done);
        }
    });
    outcome
}
