//! Timing for the speed figures of `ringtire bench`: wall-clock time, and the CPU time of
//! the measuring thread where the OS reports it, so that time-slicing with other processes
//! on a shared machine does not lower a single-core figure.

use std::time::Instant;

/// A clock started at construction.
#[derive(Debug, Clone, Copy)]
pub struct Stopwatch {
    wall_start: Instant,
    cpu_start: Option<f64>,
}

impl Stopwatch {
    /// Start measuring now.
    pub fn start() -> Self {
        Self {
            cpu_start: thread_cpu_seconds(),
            wall_start: Instant::now(),
        }
    }

    /// Wall-clock time since the start [s].
    pub fn wall(&self) -> f64 {
        self.wall_start.elapsed().as_secs_f64()
    }

    /// Time spent by this thread since the start [s]: its CPU time where Linux reports it
    /// (`/proc/thread-self/schedstat`), else the wall-clock time.
    pub fn spent(&self) -> f64 {
        match (self.cpu_start, thread_cpu_seconds()) {
            (Some(a), Some(b)) if b > a => b - a,
            _ => self.wall(),
        }
    }
}

/// CPU time consumed by the calling thread [s] (Linux `/proc/thread-self/schedstat`, whose
/// first field is the time on CPU in ns); `None` where unavailable.
fn thread_cpu_seconds() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = text.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spent_time_is_positive_and_at_most_wall_time_plus_scheduling_slack() {
        let clock = Stopwatch::start();
        let mut x = 0.0f64;
        while clock.wall() < 0.02 {
            x = std::hint::black_box(x + 1.0);
        }
        let (spent, wall) = (clock.spent(), clock.wall());
        assert!(spent > 0.0);
        // CPU time of one thread cannot exceed the wall time (10 ms scheduler granularity).
        assert!(spent <= wall + 0.01, "spent {spent} s, wall {wall} s");
    }
}
