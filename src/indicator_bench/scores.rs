//! Scores of one indicator against a binary label, sorted once, and the
//! reasons a separation metric can be undefined.

use serde::Serialize;

/// Which side of a threshold (or of the rank order) means "positive".
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Direction {
    /// High scores mean positive.
    Higher,
    /// Low scores mean positive.
    Lower,
}

impl Direction {
    /// `higher` or `lower`.
    pub fn as_str(self) -> &'static str {
        match self {
            Direction::Higher => "higher",
            Direction::Lower => "lower",
        }
    }

    /// The threshold rule's comparison: `>` for higher, `<` for lower.
    pub fn comparison(self) -> &'static str {
        match self {
            Direction::Higher => ">",
            Direction::Lower => "<",
        }
    }
}

/// Why a separation metric has no value (reported, never a NaN).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, thiserror::Error)]
#[serde(rename_all = "snake_case")]
pub enum Undefined {
    /// No finite score carries the positive label.
    #[error("no positive values")]
    NoPositives,
    /// No finite score carries the negative label.
    #[error("no negative values")]
    NoNegatives,
    /// Every finite score is the same number.
    #[error("constant")]
    Constant,
}

impl Undefined {
    /// Short machine-readable reason (`no_positives`, `no_negatives`,
    /// `constant`).
    pub fn as_str(self) -> &'static str {
        match self {
            Undefined::NoPositives => "no_positives",
            Undefined::NoNegatives => "no_negatives",
            Undefined::Constant => "constant",
        }
    }
}

/// Finite scores with their labels, sorted by score (ascending), with the
/// class counts: the input of [`super::auc::auc_of_sorted`] and
/// [`super::balanced_accuracy::best_balanced_accuracy_of_sorted`].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SortedScores {
    /// `(score, is_positive)`, ascending by score; every score finite.
    pub values: Vec<(f64, bool)>,
    /// Positives among `values`.
    pub n_pos: u64,
    /// Negatives among `values`.
    pub n_neg: u64,
    /// Inputs left out because the score was null, NaN or infinite.
    pub n_excluded: u64,
}

impl SortedScores {
    /// Keeps the finite scores of `pairs` (`None`, NaN and ±∞ are counted
    /// in [`SortedScores::n_excluded`]) and sorts them; O(n log n).
    pub fn new(pairs: impl IntoIterator<Item = (Option<f64>, bool)>) -> Self {
        let mut s = SortedScores::default();
        for (v, label) in pairs {
            match v {
                Some(x) if x.is_finite() => {
                    s.values.push((x, label));
                    if label {
                        s.n_pos += 1;
                    } else {
                        s.n_neg += 1;
                    }
                }
                _ => s.n_excluded += 1,
            }
        }
        s.values.sort_by(|a, b| a.0.total_cmp(&b.0));
        s
    }

    /// Scores already sorted ascending and finite (the caller's
    /// guarantee, checked in debug builds), with `n_excluded` inputs left
    /// out before.
    pub fn from_sorted(values: Vec<(f64, bool)>, n_excluded: u64) -> Self {
        crate::invariant!(values.iter().all(|v| v.0.is_finite()));
        crate::invariant!(values.windows(2).all(|w| w[0].0 <= w[1].0));
        let n_pos = values.iter().filter(|v| v.1).count() as u64;
        SortedScores {
            n_neg: values.len() as u64 - n_pos,
            n_pos,
            values,
            n_excluded,
        }
    }

    /// Why no metric can be computed, if so: an empty class, or a single
    /// distinct score.
    pub fn undefined(&self) -> Option<Undefined> {
        if self.n_pos == 0 {
            Some(Undefined::NoPositives)
        } else if self.n_neg == 0 {
            Some(Undefined::NoNegatives)
        } else if self.values.first().map(|v| v.0) == self.values.last().map(|v| v.0) {
            Some(Undefined::Constant)
        } else {
            None
        }
    }

    /// The tie groups: `(first index, one past the last, positives in
    /// the group)` for each run of equal scores, ascending.
    pub fn tie_groups(&self) -> TieGroups<'_> {
        TieGroups {
            values: &self.values,
            start: 0,
        }
    }
}

/// Iterator over the runs of equal scores of a [`SortedScores`].
#[derive(Debug, Clone)]
pub struct TieGroups<'a> {
    values: &'a [(f64, bool)],
    start: usize,
}

/// One run of equal scores.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TieGroup {
    /// The shared score.
    pub score: f64,
    /// Index of its first element in the sorted scores.
    pub start: usize,
    /// One past its last element.
    pub end: usize,
    /// Positives in the run.
    pub n_pos: u64,
}

impl Iterator for TieGroups<'_> {
    type Item = TieGroup;

    fn next(&mut self) -> Option<TieGroup> {
        let start = self.start;
        let score = self.values.get(start)?.0;
        let mut end = start;
        let mut n_pos = 0;
        while end < self.values.len() && self.values[end].0 == score {
            n_pos += u64::from(self.values[end].1);
            end += 1;
        }
        self.start = end;
        Some(TieGroup {
            score,
            start,
            end,
            n_pos,
        })
    }
}
