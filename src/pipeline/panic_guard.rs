//! One policy for a panic inside one scenario (a solver bug): it is
//! recorded as that scenario's failure, with the panic message as the
//! reason, and the run goes on. `rubgen sweep` guards each speed and
//! `rubgen generate` each candidate with [`catch_panic`].

use std::any::Any;
use std::panic::{AssertUnwindSafe, catch_unwind};

/// Runs `f`; a panic becomes `Err` with the reason of [`panic_message`]
/// naming `stage` (the default panic hook still prints it to stderr).
///
/// `f` runs under [`AssertUnwindSafe`]: after a panic the caller keeps
/// nothing of what `f` was building but the reason.
pub fn catch_panic<T>(stage: &str, f: impl FnOnce() -> T) -> Result<T, String> {
    catch_unwind(AssertUnwindSafe(f)).map_err(|payload| panic_message(stage, payload.as_ref()))
}

/// A panic payload as a failure reason: "`stage` panicked (a bug, please
/// report it): `message`" (the message of `panic!` with a string, else
/// "unknown payload").
pub fn panic_message(stage: &str, payload: &(dyn Any + Send)) -> String {
    let message = payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown payload".into());
    format!("{stage} panicked (a bug, please report it): {message}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_value_passes_through() {
        assert_eq!(catch_panic("solver", || 42), Ok(42));
    }

    #[test]
    fn a_panic_with_a_literal_becomes_its_message() {
        let r: Result<(), String> = catch_panic("solver", || panic!("matrix is singular"));
        assert_eq!(
            r,
            Err("solver panicked (a bug, please report it): matrix is singular".into())
        );
    }

    #[test]
    fn a_panic_with_a_formatted_message_keeps_it() {
        let n = 3;
        let r: Result<(), String> = catch_panic("solver", || panic!("step {n} diverged"));
        assert_eq!(
            r,
            Err("solver panicked (a bug, please report it): step 3 diverged".into())
        );
    }

    #[test]
    fn an_index_out_of_bounds_is_caught() {
        let v: Vec<f64> = Vec::new();
        let r = catch_panic("feature stage", || v[std::hint::black_box(1)]);
        let reason = r.unwrap_err();
        assert!(
            reason.starts_with(
                "feature stage panicked (a bug, please report it): index out of bounds"
            ),
            "{reason}"
        );
    }

    #[test]
    fn a_foreign_payload_is_named_unknown() {
        let r: Result<(), String> = catch_panic("solver", || std::panic::panic_any(7_u32));
        assert_eq!(
            r,
            Err("solver panicked (a bug, please report it): unknown payload".into())
        );
    }
}
