//! Two-track road profiles: a height per wheel track along x, from a CSV file
//! (`x_m,z_left_m,z_right_m`) or generated (ISO 8608).
//!
//! Along x the heights are interpolated linearly between samples. Across y they are
//! interpolated linearly between the track centres `y = ±track_width/2` (left is +y,
//! ISO 8855) and held constant beyond them. Before the first and after the last sample
//! the profile is held ([`Extension::Hold`]) or repeats ([`Extension::Periodic`]).

use std::path::Path;

use crate::table::read_columns;
use crate::{Road, RoadError};

/// What the profile does outside its x range.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Extension {
    /// The first and last samples are held.
    Hold,
    /// The profile repeats with period `n·dx` (uniform grids only).
    Periodic,
}

/// Sample positions along x.
#[derive(Debug, Clone, PartialEq)]
enum Grid {
    /// `x_i = x0 + i·dx`.
    Uniform { x0: f64, dx: f64 },
    /// Strictly increasing positions [m].
    Table(Vec<f64>),
}

/// A road given by a left and a right track profile.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackProfile {
    grid: Grid,
    left: Vec<f64>,
    right: Vec<f64>,
    half_track: f64,
    extension: Extension,
    friction: f64,
}

impl TrackProfile {
    /// A profile sampled at `x0 + i·dx` [m], with left/right track heights [m] and the
    /// distance between the track centres [m].
    pub fn uniform(
        x0: f64,
        dx: f64,
        left: Vec<f64>,
        right: Vec<f64>,
        track_width: f64,
        extension: Extension,
    ) -> Self {
        assert!(left.len() == right.len() && left.len() >= 2 && dx > 0.0);
        TrackProfile {
            grid: Grid::Uniform { x0, dx },
            left,
            right,
            half_track: 0.5 * track_width,
            extension,
            friction: 1.0,
        }
    }

    /// The same profile with a friction scale [-].
    pub fn with_friction(mut self, friction: f64) -> Self {
        self.friction = friction;
        self
    }

    /// Reads the columns `x_m`, `z_left_m`, `z_right_m` of a CSV file (by name; x strictly
    /// increasing, at least two rows) shifted by `x_offset` [m]; held outside its range.
    pub fn from_csv(path: &Path, x_offset: f64, track_width: f64) -> Result<Self, RoadError> {
        let data = |line: usize, message: String| RoadError::Data {
            path: path.to_path_buf(),
            line,
            message,
        };
        let (mut xs, mut left, mut right) = (Vec::new(), Vec::new(), Vec::new());
        for (line, [x, zl, zr]) in read_columns(path, ["x_m", "z_left_m", "z_right_m"])? {
            if let Some(&last) = xs.last()
                && x + x_offset <= last
            {
                return Err(data(line, "x_m must increase strictly".into()));
            }
            xs.push(x + x_offset);
            left.push(zl);
            right.push(zr);
        }
        if xs.len() < 2 {
            return Err(data(0, "needs at least two rows".into()));
        }
        let n = xs.len();
        let dx = (xs[n - 1] - xs[0]) / (n - 1) as f64;
        let uniform = xs
            .iter()
            .enumerate()
            .all(|(i, &x)| (x - (xs[0] + i as f64 * dx)).abs() <= 1e-9 * dx.max(1.0));
        let grid = if uniform {
            Grid::Uniform { x0: xs[0], dx }
        } else {
            Grid::Table(xs)
        };
        Ok(TrackProfile {
            grid,
            left,
            right,
            half_track: 0.5 * track_width,
            extension: Extension::Hold,
            friction: 1.0,
        })
    }

    /// Left and right track heights at x [m].
    #[inline(always)]
    pub fn tracks(&self, x: f64) -> (f64, f64) {
        let (left, right) = (&self.left[..], &self.right[..self.left.len()]);
        let n = left.len();
        let (i, j, t) = match &self.grid {
            Grid::Uniform { x0, dx } => {
                let f = (x - x0) / dx;
                match self.extension {
                    Extension::Hold => {
                        let f = f.clamp(0.0, (n - 1) as f64);
                        let i = (f as i64).min(n as i64 - 2);
                        let t = f - i as f64;
                        (i as usize, i as usize + 1, t)
                    }
                    Extension::Periodic => {
                        let f = if (0.0..n as f64).contains(&f) {
                            f
                        } else {
                            f.rem_euclid(n as f64)
                        };
                        // f in [0, n] (or NaN): t = f − i is exact and in [0, 1]
                        let i = (f as i64).min(n as i64 - 1);
                        let t = f - i as f64;
                        let i = i as usize;
                        (i, if i + 1 == n { 0 } else { i + 1 }, t)
                    }
                }
            }
            Grid::Table(xs) => {
                let k = xs.partition_point(|&xi| xi <= x).clamp(1, n - 1);
                let t = ((x - xs[k - 1]) / (xs[k] - xs[k - 1])).clamp(0.0, 1.0);
                (k - 1, k, t)
            }
        };
        let l = left[i] + t * (left[j] - left[i]);
        let r = right[i] + t * (right[j] - right[i]);
        (l, r)
    }
}

impl TrackProfile {
    /// Height at (x, y) [m]: the tracks' heights at x, linear between the track centres.
    #[inline(always)]
    fn height_at(&self, x: f64, y: f64) -> f64 {
        let (l, r) = self.tracks(x);
        let t = ((y + self.half_track) / (2.0 * self.half_track)).clamp(0.0, 1.0);
        r + t * (l - r)
    }
}

impl Road for TrackProfile {
    #[inline]
    fn height(&self, x: f64, y: f64) -> f64 {
        self.height_at(x, y)
    }

    /// The same heights as [`TrackProfile::height`], in one loop (no call per point). The
    /// trait's default, the same loop over `height`, was measured to call it per point:
    /// +5.3 k instructions per step of the ring vehicle on the rough road.
    fn heights(&self, xy: &[(f64, f64)], z: &mut [f64]) {
        for (zi, &(x, y)) in z.iter_mut().zip(xy) {
            *zi = self.height_at(x, y);
        }
    }

    #[inline]
    fn friction(&self, _x: f64, _y: f64) -> f64 {
        self.friction
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A fresh, empty folder under the system's temporary folder, removed with everything
    /// in it when the returned guard is dropped (also when the test panics).
    fn scratch() -> tempfile::TempDir {
        tempfile::Builder::new()
            .prefix("ringtire-road-profile-")
            .tempdir()
            .unwrap()
    }

    /// Write `text` to `<dir>/<name>` and return that path.
    fn write(dir: &tempfile::TempDir, name: &str, text: &str) -> std::path::PathBuf {
        let p = dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        p
    }

    #[test]
    fn interpolates_along_and_across() {
        let dir = scratch();
        let p = write(
            &dir,
            "a.csv",
            "x_m,z_left_m,z_right_m\n0,0,0\n1,0.02,0.01\n3,0.02,0.03\n",
        );
        let r = TrackProfile::from_csv(&p, 10.0, 1.6).unwrap();
        assert_eq!(r.height(10.5, 0.8), 0.01);
        assert_eq!(r.height(10.5, -0.8), 0.005);
        assert!((r.height(10.5, 0.0) - 0.0075).abs() < 1e-15);
        assert_eq!(r.height(10.5, 3.0), 0.01); // held beyond the left track
        assert!((r.height(12.0, -0.8) - 0.02).abs() < 1e-15);
        assert_eq!(r.height(-5.0, 0.8), 0.0); // held before the start
        assert_eq!(r.height(99.0, -2.0), 0.03); // held after the end
    }

    #[test]
    fn uniform_periodic_wraps() {
        let r = TrackProfile::uniform(
            0.0,
            0.5,
            vec![0.0, 1.0, 2.0],
            vec![0.0, 1.0, 2.0],
            1.0,
            Extension::Periodic,
        );
        assert_eq!(r.height(0.25, 0.0), 0.5);
        assert_eq!(r.height(1.25, 0.0), 1.0); // between the last and the first sample
        assert_eq!(r.height(1.75, 0.0), 0.5);
        assert_eq!(r.height(-0.25, 0.0), 1.0);
    }

    #[test]
    fn batch_heights_are_the_pointwise_heights() {
        let left: Vec<f64> = (0..50).map(|i| (0.37 * i as f64).sin() * 0.01).collect();
        let right: Vec<f64> = left.iter().map(|z| 0.5 * z + 0.001).collect();
        for extension in [Extension::Hold, Extension::Periodic] {
            let r = TrackProfile::uniform(-0.3, 0.05, left.clone(), right.clone(), 1.5, extension);
            let xy: Vec<(f64, f64)> = (0..400)
                .map(|i| (-1.0 + 0.0093 * i as f64, -1.0 + 0.0051 * i as f64))
                .collect();
            let mut z = vec![0.0; xy.len()];
            r.heights(&xy, &mut z);
            for (&(x, y), &zi) in xy.iter().zip(&z) {
                assert_eq!(zi.to_bits(), r.height(x, y).to_bits(), "({x}, {y})");
            }
        }
    }

    #[test]
    fn malformed_csv_is_an_error_with_line() {
        let dir = scratch();
        let p = write(&dir, "b.csv", "x_m,z_left_m,z_right_m\n0,0,0\n1,abc,0\n");
        let e = TrackProfile::from_csv(&p, 0.0, 1.5)
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 3") && e.contains("z_left_m"), "{e}");
        let p = write(&dir, "c.csv", "x_m,z_left_m,z_right_m\n0,0,0\n0,1,0\n");
        let e = TrackProfile::from_csv(&p, 0.0, 1.5)
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 3") && e.contains("increase"), "{e}");
        let p = write(&dir, "d.csv", "x,zl,zr\n0,0,0\n1,1,0\n");
        assert!(
            TrackProfile::from_csv(&p, 0.0, 1.5)
                .unwrap_err()
                .to_string()
                .contains("header")
        );
        let p = write(&dir, "e.csv", "x_m,z_left_m,z_right_m\n0,0,0\n1,1\n");
        assert!(
            TrackProfile::from_csv(&p, 0.0, 1.5)
                .unwrap_err()
                .to_string()
                .contains("line 3")
        );
        let p = write(&dir, "f.csv", "x_m,z_left_m,z_right_m\n0,0,NaN\n1,1,0\n");
        assert!(TrackProfile::from_csv(&p, 0.0, 1.5).is_err());
    }
}
