//! Seeding: every random stream of a dataset, derived from
//! `(master seed, purpose, attempt, scenario index)`, so that a dataset
//! is the same on any machine, thread count or sharding (README, "Who it
//! is for").
//!
//! # Derivation (stable; changing it changes every dataset)
//!
//! A stream is a [`ChaCha8Rng`] with
//!
//! * **key** (256 bits) = four little-endian `u64` words
//!   `[f(master ^ K0), f(purpose.code() ^ K1), f(attempt ^ K2), f(K3)]`,
//!   where `f` is the SplitMix64 finaliser ([`mix64`], a bijection on `u64`)
//!   and `K0..K3` are the fixed constants below;
//! * **stream** (ChaCha's 64-bit nonce) = the scenario index;
//! * **word position** 0.
//!
//! Because `f` is a bijection and each input sits in its own key word, the
//! map `(master, purpose, attempt) -> key` is injective: two different
//! triples never share a key, and two scenarios of one key never share a
//! ChaCha stream. Nothing depends on which thread or shard asks, or on how
//! many streams were drawn before. `thread_rng` and `StdRng` are never used
//! (`StdRng`'s algorithm is not promised stable across rand versions).
//!
//! Uniform variates are built here from raw `u64` words ([`unit_f64`],
//! [`below`]) rather than through `rand`'s distributions, so that a rand
//! upgrade cannot silently change which numbers a recipe produces.

use rand::RngCore;
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::SeedableRng;

/// Key-word salts (the first 64 bits of the fractional parts of √2, √3,
/// √5, √7); any fixed distinct values would do.
const KEY_SALTS: [u64; 4] = [
    0x6A09_E667_F3BC_C908,
    0xBB67_AE85_84CA_A73B,
    0x3C6E_F372_FE94_F82B,
    0xA54F_F53A_5F1D_36F1,
];

/// What a random stream is for. Each purpose has its own key, so adding a
/// draw for one purpose never shifts the numbers of another.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Purpose {
    /// The scenario's parameter draws (one `u64` per sampling dimension).
    Parameters,
    /// The Latin-hypercube permutation keys of the whole recipe (stream =
    /// dimension slot, not scenario index).
    LatinHypercube,
    /// Measurement noise of one channel (see [`crate::sensors::Channel`]).
    Noise(u32),
    /// Slow speed fluctuation of a scenario.
    SpeedFluctuation,
    /// Train/validation/test assignment.
    Split,
    /// Absolute noise floor of one channel ([`crate::noise::NoiseFloor`]):
    /// a stream of its own, so the floor leaves the white and pink numbers
    /// of [`Purpose::Noise`] as they were.
    NoiseFloor(u32),
    /// The ambient force on a scenario's frame.
    Ambient,
}

impl Purpose {
    /// Stable numeric code that enters the key. Never renumber.
    pub fn code(self) -> u64 {
        match self {
            Purpose::Parameters => 1,
            Purpose::LatinHypercube => 2,
            Purpose::Noise(channel) => (3 << 32) | u64::from(channel),
            Purpose::SpeedFluctuation => 4,
            Purpose::Split => 5,
            Purpose::NoiseFloor(channel) => (6 << 32) | u64::from(channel),
            Purpose::Ambient => 7,
        }
    }
}

/// The SplitMix64 output function (Steele, Lea & Flood 2014): a bijective
/// avalanche mix of one `u64`.
pub fn mix64(x: u64) -> u64 {
    let mut z = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The 256-bit ChaCha key of `(master_seed, purpose, attempt)`.
pub fn key(master_seed: u64, purpose: Purpose, attempt: u32) -> [u8; 32] {
    let words = [
        mix64(master_seed ^ KEY_SALTS[0]),
        mix64(purpose.code() ^ KEY_SALTS[1]),
        mix64(u64::from(attempt) ^ KEY_SALTS[2]),
        mix64(KEY_SALTS[3]),
    ];
    let mut bytes = [0u8; 32];
    for (chunk, word) in bytes.chunks_exact_mut(8).zip(words) {
        chunk.copy_from_slice(&word.to_le_bytes());
    }
    bytes
}

/// The stream of scenario `index` for `purpose` (attempt 0).
pub fn stream(master_seed: u64, purpose: Purpose, index: u64) -> ChaCha8Rng {
    stream_for_attempt(master_seed, purpose, index, 0)
}

/// The stream of scenario `index` for `purpose`, candidate `attempt`
/// (rejection balancing draws fresh candidates 1, 2, ... for one slot).
pub fn stream_for_attempt(
    master_seed: u64,
    purpose: Purpose,
    index: u64,
    attempt: u32,
) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::from_seed(key(master_seed, purpose, attempt));
    rng.set_stream(index);
    rng
}

/// A uniform variate in [0, 1) with 53 random bits: `(w >> 11) · 2⁻⁵³` for
/// the next `u64` word `w`. Consumes exactly one `u64`.
pub fn unit_f64(rng: &mut impl RngCore) -> f64 {
    const SCALE: f64 = 1.0 / (1u64 << 53) as f64;
    (rng.next_u64() >> 11) as f64 * SCALE
}

/// A uniform variate in (0, 1): [`unit_f64`] shifted by half a step, so it
/// is never 0 (safe for logarithms).
pub fn open_unit_f64(rng: &mut impl RngCore) -> f64 {
    const HALF_STEP: f64 = 0.5 / (1u64 << 53) as f64;
    unit_f64(rng) + HALF_STEP
}

/// An unbiased integer in `0..n` (`n ≥ 1`) by rejection of the top partial
/// range of `u64`. `below(rng, 0)` returns 0.
pub fn below(rng: &mut impl RngCore, n: u64) -> u64 {
    if n <= 1 {
        return 0;
    }
    // Largest multiple of n that fits: accept w < zone, return w mod n.
    let zone = u64::MAX - (u64::MAX % n + 1) % n;
    loop {
        let w = rng.next_u64();
        if w <= zone {
            return w % n;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_is_in_half_open_interval() {
        let mut rng = stream(1, Purpose::Parameters, 0);
        for _ in 0..10_000 {
            let u = unit_f64(&mut rng);
            assert!((0.0..1.0).contains(&u));
            let v = open_unit_f64(&mut rng);
            assert!(v > 0.0 && v < 1.0);
        }
    }

    #[test]
    fn below_covers_the_range_only() {
        let mut rng = stream(2, Purpose::Split, 3);
        let mut seen = [0usize; 7];
        for _ in 0..7000 {
            seen[below(&mut rng, 7) as usize] += 1;
        }
        // Each count is Binomial(7000, 1/7): mean 1000, sd 29.3; 5 sd = 146.
        assert!(seen.iter().all(|&c| (854..=1146).contains(&c)), "{seen:?}");
    }

    #[test]
    fn purpose_codes_are_distinct() {
        let codes = [
            Purpose::Parameters.code(),
            Purpose::LatinHypercube.code(),
            Purpose::Noise(0).code(),
            Purpose::Noise(1).code(),
            Purpose::SpeedFluctuation.code(),
            Purpose::Split.code(),
            Purpose::NoiseFloor(0).code(),
            Purpose::NoiseFloor(1).code(),
            Purpose::NoiseFloor(1024).code(),
        ];
        for (i, a) in codes.iter().enumerate() {
            for b in &codes[i + 1..] {
                assert_ne!(a, b);
            }
        }
    }
}
