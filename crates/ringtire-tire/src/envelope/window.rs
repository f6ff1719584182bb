//! A sliding window of integer-indexed slots in a ring buffer, `width` values per slot.
//!
//! The enveloper keeps its road samples, their fine interpolation and the cam-height
//! nodes in windows like this, indexed by position along the wheel's path (the samples
//! and fine points as blocks of rows, one SIMD vector each). As the wheel advances only
//! the slots entering the window are computed; nothing is allocated.

use std::ops::Range;

/// Ring buffer over the index range `[lo, hi)`.
#[derive(Debug, Clone)]
pub(crate) struct Window<T = f64> {
    lo: i64,
    hi: i64,
    mask: usize,
    width: usize,
    data: Vec<T>,
}

impl<T: Copy + Default> Window<T> {
    /// A window holding at least `capacity` consecutive indices of `width` values each.
    pub(crate) fn new(capacity: usize, width: usize) -> Self {
        let cap = capacity.next_power_of_two();
        Self {
            lo: 0,
            hi: 0,
            mask: cap - 1,
            width,
            data: vec![T::default(); cap * width],
        }
    }

    /// Number of indices the window can hold.
    pub(crate) fn capacity(&self) -> usize {
        self.mask + 1
    }

    /// Forget every slot.
    pub(crate) fn clear(&mut self) {
        self.lo = 0;
        self.hi = 0;
    }

    #[inline]
    fn offset(&self, index: i64) -> usize {
        // two's-complement wrap of negative indices is intended: the mask keeps the slot
        (index as usize & self.mask) * self.width
    }

    /// The values at `index` (which must lie in the window).
    #[inline]
    pub(crate) fn slot(&self, index: i64) -> &[T] {
        debug_assert!((self.lo..self.hi).contains(&index));
        let o = self.offset(index);
        &self.data[o..o + self.width]
    }

    /// The values at `index`, to fill it.
    #[inline]
    pub(crate) fn slot_mut(&mut self, index: i64) -> &mut [T] {
        let o = self.offset(index);
        let w = self.width;
        &mut self.data[o..o + w]
    }

    /// Value `j` at `index`.
    #[inline]
    pub(crate) fn get(&self, index: i64, j: usize) -> T {
        debug_assert!((self.lo..self.hi).contains(&index));
        self.data[self.offset(index) + j]
    }

    /// Value `j` of every index in `range` (inclusive, within the window), in order,
    /// folded by `f` from `init`.
    #[inline]
    pub(crate) fn fold_column<A>(
        &self,
        range: (i64, i64),
        j: usize,
        init: A,
        mut f: impl FnMut(A, T) -> A,
    ) -> A {
        debug_assert!(self.lo <= range.0 && range.1 < self.hi);
        let len = self.data.len();
        let mut o = self.offset(range.0) + j;
        let mut acc = init;
        for _ in 0..(range.1 - range.0 + 1) {
            acc = f(acc, self.data[o]);
            // the next index's slot, past the ring buffer's end at its start
            o += self.width;
            if o >= len {
                o -= len;
            }
        }
        acc
    }

    /// Make the window cover `need` (at most `capacity()` long), dropping slots on the
    /// far side. Returns the (up to two) index ranges that entered and must be filled.
    pub(crate) fn cover(&mut self, need: Range<i64>) -> [Range<i64>; 2] {
        let cap = self.capacity() as i64;
        debug_assert!(need.end - need.start <= cap);
        if self.lo >= self.hi || need.end <= self.lo || need.start >= self.hi {
            self.lo = need.start;
            self.hi = need.end;
            return [need, 0..0];
        }
        let mut fill = [0..0, 0..0];
        if need.start < self.lo {
            fill[0] = need.start..self.lo;
            self.lo = need.start;
            self.hi = self.hi.min(self.lo + cap);
        }
        if need.end > self.hi {
            fill[1] = self.hi..need.end;
            self.hi = need.end;
            self.lo = self.lo.max(self.hi - cap);
        }
        fill
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sliding_keeps_old_slots_and_reports_new_ones() {
        let mut w = Window::<f64>::new(8, 1);
        assert_eq!(w.cover(-3..2), [-3..2, 0..0]);
        for i in -3..2 {
            w.slot_mut(i)[0] = i as f64;
        }
        assert_eq!(w.cover(0..6), [0..0, 2..6]);
        for i in 2..6 {
            w.slot_mut(i)[0] = i as f64;
        }
        for i in -2..6 {
            assert_eq!(w.get(i, 0), i as f64);
        }
        // a column over the ring buffer's wrap, in index order
        let seen = w.fold_column((-2, 5), 0, Vec::new(), |mut v, z| {
            v.push(z);
            v
        });
        assert_eq!(seen, (-2..6).map(|i| i as f64).collect::<Vec<_>>());
        // moving back re-enters slots that were overwritten
        assert_eq!(w.cover(-4..1), [-4..-2, 0..0]);
        assert_eq!(w.cover(20..22), [20..22, 0..0]);
    }
}
