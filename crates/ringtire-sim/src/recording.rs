//! The recorded time histories of a run: one column per channel on a common time base.

use ringtire_core::Channel;

/// Time histories sampled at a fixed rate. `columns[i][k]` is channel `i` at `time[k]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Recording {
    /// Channel metadata, in column order.
    pub channels: Vec<Channel>,
    /// Sample times [s].
    pub time: Vec<f64>,
    /// One column of samples per channel, in SI units.
    pub columns: Vec<Vec<f64>>,
}

impl Recording {
    /// An empty recording of `channels`, with room for `capacity` samples, or the
    /// allocator's error when that memory cannot be had.
    pub fn try_new(
        channels: Vec<Channel>,
        capacity: usize,
    ) -> Result<Self, std::collections::TryReserveError> {
        let column = || -> Result<Vec<f64>, std::collections::TryReserveError> {
            let mut v = Vec::new();
            v.try_reserve_exact(capacity)?;
            Ok(v)
        };
        let columns = channels
            .iter()
            .map(|_| column())
            .collect::<Result<_, _>>()?;
        Ok(Self {
            channels,
            time: column()?,
            columns,
        })
    }

    /// Append one sample row taken at `t` (`row.len()` equals the channel count).
    pub fn push(&mut self, t: f64, row: &[f64]) {
        debug_assert_eq!(row.len(), self.columns.len());
        self.time.push(t);
        for (column, &v) in self.columns.iter_mut().zip(row) {
            column.push(v);
        }
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.time.len()
    }

    /// True when nothing was recorded.
    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }

    /// Column index of the channel called `name`.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.channels.iter().position(|c| c.name == name)
    }

    /// The samples and unit of the channel called `name`.
    pub fn get(&self, name: &str) -> Option<(&[f64], &'static str)> {
        self.index(name)
            .map(|i| (self.columns[i].as_slice(), self.channels[i].unit))
    }

    /// Sample rate [Hz] (from the first two samples; 0 with fewer than two).
    pub fn sample_rate_hz(&self) -> f64 {
        if self.time.len() < 2 {
            0.0
        } else {
            1.0 / (self.time[1] - self.time[0])
        }
    }

    /// Append `delta.<name>` = this − `baseline` for each channel named in `names`
    /// (both recordings on the same time base; with no names, any two recordings).
    /// Unknown names are returned as an error.
    pub fn add_deltas(&mut self, baseline: &Recording, names: &[String]) -> Result<(), String> {
        if !names.is_empty() && baseline.len() != self.len() {
            return Err(format!(
                "baseline has {} samples, the run {}",
                baseline.len(),
                self.len()
            ));
        }
        for name in names {
            let (run, unit) = self
                .get(name)
                .ok_or_else(|| format!("delta channel `{name}` is not recorded"))?;
            let (base, _) = baseline
                .get(name)
                .ok_or_else(|| format!("delta channel `{name}` is not in the baseline run"))?;
            let delta: Vec<f64> = run.iter().zip(base).map(|(a, b)| a - b).collect();
            self.channels
                .push(Channel::new(format!("delta.{name}"), unit));
            self.columns.push(delta);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deltas_subtract_the_baseline_sample_by_sample() {
        let ch = vec![Channel::new("fx", "N")];
        let mut run = Recording::try_new(ch.clone(), 2).unwrap();
        let mut base = Recording::try_new(ch, 2).unwrap();
        run.push(0.0, &[5.0]);
        run.push(0.1, &[7.0]);
        base.push(0.0, &[1.0]);
        base.push(0.1, &[2.0]);
        run.add_deltas(&base, &["fx".to_string()]).unwrap();
        assert_eq!(run.get("delta.fx"), Some((&[4.0, 5.0][..], "N")));
        assert!(run.add_deltas(&base, &["fy".to_string()]).is_err());
    }
}
