//! The reduced-casing cache is bounded: a run that samples the casing
//! geometry per scenario must not keep every model (memory flat in the
//! scenario count, docs/design.md, section 4.5). Its own test binary, so no other
//! test touches the process-wide cache meanwhile.

use rubgen::model::casing::cache::CACHE_CAPACITY;
use rubgen::model::casing::{CasingParams, reduced_casing};
use std::sync::Arc;

fn casing(i: usize) -> CasingParams {
    CasingParams {
        axial_elements: 4,
        circumferential_elements: 16,
        thickness_m: 0.004 + 1e-5 * i as f64,
        ..Default::default()
    }
}

#[test]
fn least_recently_used_casing_is_evicted_beyond_capacity() {
    let first = reduced_casing(&casing(0)).unwrap();
    let built: Vec<_> = (1..CACHE_CAPACITY)
        .map(|i| reduced_casing(&casing(i)).unwrap())
        .collect();
    // Still cached: the same Arc comes back (and is now the most recent).
    assert!(Arc::ptr_eq(&first, &reduced_casing(&casing(0)).unwrap()));
    let second = reduced_casing(&casing(1)).unwrap();
    // One more distinct casing evicts the least recently used one: casing 2.
    reduced_casing(&casing(CACHE_CAPACITY)).unwrap();
    assert!(Arc::ptr_eq(&first, &reduced_casing(&casing(0)).unwrap()));
    assert!(Arc::ptr_eq(&second, &reduced_casing(&casing(1)).unwrap()));
    let again = reduced_casing(&casing(2)).unwrap();
    assert!(
        !Arc::ptr_eq(&built[1], &again),
        "casing 2 should have been evicted and rebuilt"
    );
    assert_eq!(
        again.params,
        casing(2),
        "a rebuilt casing has the requested parameters"
    );
}
