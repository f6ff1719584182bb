//! A sliding window of integer-indexed slots in a ring buffer, `width` values per slot.
//!
//! The enveloper keeps its road samples, their fine interpolation and the cam-height
//! nodes in windows like this, indexed by position along the wheel's path (the samples
//! and fine points as blocks of rows, one SIMD vector each). As the wheel advances only
//! the slots entering the window are computed; nothing is allocated. A [`Mirrored`]
//! window stores every slot twice, `capacity` slots apart, so that each run of
//! consecutive indices is contiguous (the cam search walks it without index arithmetic);
//! a [`Window`] stores it once and is filled slot by slot.

use std::ops::Range;

/// Ring buffer over the index range `[lo, hi)`; `MIRRORED`: every slot is also stored
/// `capacity` slots later.
#[derive(Debug, Clone)]
pub(crate) struct Ring<T, const MIRRORED: bool> {
    lo: i64,
    hi: i64,
    mask: usize,
    width: usize,
    data: Vec<T>,
}

/// A window filled slot by slot ([`Window::slot_mut`]) and read value by value.
pub(crate) type Window<T = f64> = Ring<T, false>;

/// A window whose every range is one contiguous slice ([`Mirrored::run`]), filled with
/// [`Mirrored::set`].
pub(crate) type Mirrored<T> = Ring<T, true>;

impl<T: Copy + Default, const MIRRORED: bool> Ring<T, MIRRORED> {
    /// A window holding at least `capacity` consecutive indices of `width` values each.
    pub(crate) fn new(capacity: usize, width: usize) -> Self {
        let cap = capacity.next_power_of_two();
        let copies = if MIRRORED { 2 } else { 1 };
        Self {
            lo: 0,
            hi: 0,
            mask: cap - 1,
            width,
            data: vec![T::default(); copies * cap * width],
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

impl<T: Copy + Default> Window<T> {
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
}

impl<T: Copy + Default> Mirrored<T> {
    /// Store `values` (`width` of them) at `index`, in both copies.
    #[inline]
    pub(crate) fn set(&mut self, index: i64, values: impl Iterator<Item = T>) {
        let o = self.offset(index);
        let w = self.width;
        let twin = self.capacity() * w;
        let (first, second) = self.data.split_at_mut(twin);
        for ((a, b), v) in first[o..o + w]
            .iter_mut()
            .zip(&mut second[o..o + w])
            .zip(values)
        {
            (*a, *b) = (v, v);
        }
    }

    /// The slots of `range` (within the window) one after the other, `width` values each.
    #[inline]
    pub(crate) fn run(&self, range: Range<i64>) -> &[T] {
        debug_assert!(self.lo <= range.start && range.end <= self.hi);
        let o = self.offset(range.start);
        &self.data[o..o + (range.end - range.start) as usize * self.width]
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
        // moving back re-enters slots that were overwritten
        assert_eq!(w.cover(-4..1), [-4..-2, 0..0]);
        assert_eq!(w.cover(20..22), [20..22, 0..0]);
    }

    #[test]
    fn a_mirrored_run_is_contiguous_over_the_wrap() {
        let mut w = Mirrored::<f64>::new(4, 2);
        for range in w.cover(0..4) {
            for i in range {
                w.set(i, [i as f64, -(i as f64)].into_iter());
            }
        }
        for range in w.cover(2..6) {
            for i in range {
                w.set(i, [i as f64, -(i as f64)].into_iter());
            }
        }
        assert_eq!(w.run(3..6), &[3.0, -3.0, 4.0, -4.0, 5.0, -5.0]);
    }
}
