//! The road samples under the cams: per sample index, every row's height (in row blocks,
//! a mirrored window the cam search walks) and the one height of all rows where they
//! agree (a level stretch needs no search).

use std::ops::Range;

use super::window::{Mirrored, Window};
use super::{Block, LANES};

/// Road samples along the cam rows, indexed by position along the path.
#[derive(Debug, Clone)]
pub(crate) struct Samples {
    /// Heights per row, in row blocks (padding lanes 0).
    rows: Mirrored<Block>,
    /// The height every row has at the index, or NaN where they differ.
    level: Window,
}

impl Samples {
    /// Room for at least `capacity` indices of `blocks` row blocks each.
    pub(crate) fn new(capacity: usize, blocks: usize) -> Self {
        let rows = Mirrored::new(capacity, blocks);
        let level = Window::new(rows.capacity(), 1);
        Self { rows, level }
    }

    /// Number of indices held.
    pub(crate) fn capacity(&self) -> usize {
        self.rows.capacity()
    }

    /// Forget every sample.
    pub(crate) fn clear(&mut self) {
        self.rows.clear();
        self.level.clear();
    }

    /// Cover the indices `need`; returns the ranges that entered and must be [`Self::set`].
    pub(crate) fn cover(&mut self, need: Range<i64>) -> [Range<i64>; 2] {
        self.level.cover(need.clone());
        self.rows.cover(need)
    }

    /// Store the rows' heights `z` (one per row) at index `i`.
    pub(crate) fn set(&mut self, i: i64, z: &[f64]) {
        let blocks = z
            .chunks(LANES)
            .map(|rows| Block::new(std::array::from_fn(|l| rows.get(l).map_or(0.0, |&z| z))));
        self.rows.set(i, blocks);
        let first = z[0];
        self.level.slot_mut(i)[0] = if z[1..].iter().all(|&z| z == first) {
            first
        } else {
            f64::NAN
        };
    }

    /// The row blocks of the indices `range`, one index after the other.
    #[inline]
    pub(crate) fn rows(&self, range: Range<i64>) -> &[Block] {
        self.rows.run(range)
    }

    /// The height of every row at index `i`, or NaN where the rows differ.
    #[inline]
    pub(crate) fn level(&self, i: i64) -> f64 {
        self.level.get(i, 0)
    }
}
