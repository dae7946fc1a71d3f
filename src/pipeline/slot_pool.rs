//! Runs the slots of a shard's chunks on the thread pool without a barrier
//! between chunks.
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

use super::run_scenario::{RunContext, SlotResult, run_slot};
use features::FeatureExtractor;
use std::collections::BTreeMap;
use std::ops::Range;
use std::sync::{Mutex, mpsc};

/// A finished slot: (position of its chunk in the plan, slot index, result).
type Finished = (usize, u64, SlotResult);

/// The chunks whose slots are running or waiting for the rest of their chunk.
struct Pending<'a> {
    chunks: &'a [(u64, Range<u64>)],
    /// Per chunk position: its slots' results so far, in slot order.
    slots: BTreeMap<usize, Vec<Option<SlotResult>>>,
    /// Slots spawned and not yet handed over.
    held: usize,
}

impl Pending<'_> {
    /// Waits for one slot; hands its chunk to `done` if that completes it.
    fn receive<E>(
        &mut self,
        rx: &mpsc::Receiver<Finished>,
        done: &mut impl FnMut(u64, Range<u64>, Vec<SlotResult>) -> Result<(), E>,
    ) -> Result<(), E> {
        let (pos, index, result) = rx.recv().expect("every spawned slot sends its result");
        let (chunk, range) = &self.chunks[pos];
        let slots = self
            .slots
            .get_mut(&pos)
            .expect("a spawned chunk is pending");
        slots[(index - range.start) as usize] = Some(result);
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
            for index in range.clone() {
                while pending.held >= window {
                    outcome = pending.receive(&rx, &mut done);
                    if outcome.is_err() {
                        break 'spawn;
                    }
                }
                pending.held += 1;
                let (tx, extractors) = (tx.clone(), &extractors);
                scope.spawn_fifo(move |_| {
                    let worker = rayon::current_thread_index().unwrap_or(0);
                    let mut ex = extractors[worker % extractors.len()]
                        .lock()
                        .unwrap_or_else(|poisoned| poisoned.into_inner());
                    let result = run_slot(ctx, index, &mut ex);
                    progress(1);
                    // The receiver outlives the scope; a send cannot fail.
                    let _ = tx.send((pos, index, result));
                });
            }
        }
        while outcome.is_ok() && !pending.slots.is_empty() {
            outcome = pending.receive(&rx, &mut done);
        }
    });
    outcome
}
