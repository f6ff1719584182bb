//! The first step of the C library's (x, y) → (u, v) search without history: the nearest
//! of every tenth reference-line point (and the last one). A uniform grid over those
//! points finds the same point (ties to the lowest index, as the C loop does) without
//! scanning them all.

/// The sampled reference-line points the C search looks at: 0, 10, 20, … and n − 1
/// (only point 0 when n < 10, an unsigned-arithmetic effect of the C loop).
pub(super) fn sampled(n: usize) -> Vec<usize> {
    let mut s = Vec::new();
    let mut i = 0usize;
    while i < n {
        s.push(i);
        if n < 10 || i < n - 10 {
            i += 10;
        } else if i < n - 1 {
            i = n - 1;
        } else {
            break;
        }
    }
    s
}

/// A uniform grid of the sampled points.
#[derive(Debug, Clone)]
pub(super) struct CoarseIndex {
    x0: f64,
    y0: f64,
    cell: f64,
    nx: usize,
    ny: usize,
    /// Cell `c` holds `items[starts[c]..starts[c + 1]]` (point indices, ascending).
    starts: Vec<u32>,
    items: Vec<u32>,
    /// All sampled points, for queries far outside the grid.
    all: Vec<u32>,
}

impl CoarseIndex {
    pub(super) fn new(x: &[f64], y: &[f64]) -> Self {
        let all: Vec<u32> = sampled(x.len()).into_iter().map(|i| i as u32).collect();
        let (mut x0, mut x1, mut y0, mut y1) = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        for &i in &all {
            let (px, py) = (x[i as usize], y[i as usize]);
            (x0, x1, y0, y1) = (x0.min(px), x1.max(px), y0.min(py), y1.max(py));
        }
        let extent = (x1 - x0).max(y1 - y0).max(1e-9);
        // about two points per cell along the line
        let cell = (extent / (all.len() as f64).sqrt().max(1.0)).max(extent / 512.0);
        let nx = ((x1 - x0) / cell) as usize + 1;
        let ny = ((y1 - y0) / cell) as usize + 1;
        let mut counts = vec![0u32; nx * ny + 1];
        let cell_of = |i: u32| {
            let cx = (((x[i as usize] - x0) / cell) as usize).min(nx - 1);
            let cy = (((y[i as usize] - y0) / cell) as usize).min(ny - 1);
            cy * nx + cx
        };
        for &i in &all {
            counts[cell_of(i) + 1] += 1;
        }
        for c in 0..nx * ny {
            counts[c + 1] += counts[c];
        }
        let starts = counts.clone();
        let mut fill = counts;
        let mut items = vec![0u32; all.len()];
        for &i in &all {
            let c = cell_of(i);
            items[fill[c] as usize] = i;
            fill[c] += 1;
        }
        CoarseIndex {
            x0,
            y0,
            cell,
            nx,
            ny,
            starts,
            items,
            all,
        }
    }

    /// Index of the nearest sampled point to (px, py), the lowest index among equals.
    pub(super) fn nearest(&self, x: &[f64], y: &[f64], px: f64, py: f64) -> usize {
        let d2 = |i: u32| {
            let (dx, dy) = (px - x[i as usize], py - y[i as usize]);
            dx * dx + dy * dy
        };
        let better = |a: (f64, u32), b: (f64, u32)| a.0 < b.0 || (a.0 == b.0 && a.1 < b.1);
        let fx = (px - self.x0) / self.cell;
        let fy = (py - self.y0) / self.cell;
        let (nx, ny) = (self.nx as f64, self.ny as f64);
        if fx < -4.0 * nx || fx > 5.0 * nx || fy < -4.0 * ny || fy > 5.0 * ny {
            // far away: scan (this is the C loop itself)
            let mut best = (f64::INFINITY, u32::MAX);
            for &i in &self.all {
                let c = (d2(i), i);
                if better(c, best) {
                    best = c;
                }
            }
            return first_if_none(best.1);
        }
        let cx = fx.clamp(0.0, nx - 1.0) as isize;
        let cy = fy.clamp(0.0, ny - 1.0) as isize;
        let mut best = (f64::INFINITY, u32::MAX);
        let max_ring = self.nx.max(self.ny) as isize;
        for r in 0..=max_ring {
            for gy in (cy - r).max(0)..=(cy + r).min(self.ny as isize - 1) {
                let on_edge_row = gy == cy - r || gy == cy + r;
                let step = if on_edge_row { 1 } else { (2 * r).max(1) };
                let mut gx = cx - r;
                while gx <= cx + r {
                    if gx >= 0 && gx < self.nx as isize {
                        let c = gy as usize * self.nx + gx as usize;
                        for &i in &self.items[self.starts[c] as usize..self.starts[c + 1] as usize]
                        {
                            let cand = (d2(i), i);
                            if better(cand, best) {
                                best = cand;
                            }
                        }
                    }
                    gx += step;
                }
            }
            // every point beyond ring r lies at least r cells away from the query's cell
            let reach = r as f64 * self.cell;
            if best.1 != u32::MAX && best.0 < reach * reach {
                break;
            }
        }
        first_if_none(best.1)
    }
}

/// The point found, or point 0 when no distance compared (a NaN query point or reference
/// line), where the C loop keeps its first point.
fn first_if_none(index: u32) -> usize {
    if index == u32::MAX { 0 } else { index as usize }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sampling_follows_the_c_loop() {
        assert_eq!(sampled(5), vec![0]);
        assert_eq!(sampled(10), vec![0, 9]);
        assert_eq!(sampled(25), vec![0, 10, 20, 24]);
        assert_eq!(sampled(21), vec![0, 10, 20]);
    }

    #[test]
    fn a_nan_point_finds_point_zero() {
        let x: Vec<f64> = (0..50).map(|i| i as f64).collect();
        let y: Vec<f64> = x.iter().map(|x| (x * 0.1).sin()).collect();
        let index = CoarseIndex::new(&x, &y);
        assert_eq!(index.nearest(&x, &y, f64::NAN, 1.0), 0);
        assert_eq!(index.nearest(&x, &y, 1e300, f64::NAN), 0);
    }

    #[test]
    fn grid_search_equals_scan() {
        // a spiral reference line and query points around it
        let n = 2001;
        let x: Vec<f64> = (0..n)
            .map(|i| (i as f64 * 0.01) * (i as f64 * 0.004).cos())
            .collect();
        let y: Vec<f64> = (0..n)
            .map(|i| (i as f64 * 0.01) * (i as f64 * 0.004).sin())
            .collect();
        let index = CoarseIndex::new(&x, &y);
        let s = sampled(n);
        for k in 0..5000 {
            let (px, py) = (-30.0 + 0.013 * k as f64, 25.0 * ((k as f64) * 0.37).sin());
            let mut best = (f64::INFINITY, 0);
            for &i in &s {
                let d = (px - x[i]).powi(2) + (py - y[i]).powi(2);
                if d < best.0 {
                    best = (d, i);
                }
            }
            assert_eq!(index.nearest(&x, &y, px, py), best.1, "({px}, {py})");
        }
    }
}
