//! Timing for the speed figures of `ringtire bench`: the rate of the fastest of repeated
//! runs.

use std::time::Instant;

/// Work per wall-clock second of the fastest of repeated calls of `run` (each returns the
/// work it did: simulated seconds, evaluations), repeated for about `seconds` of wall time
/// (at least once).
///
/// The fastest repetition, not the mean: on a shared machine other processes, and on a
/// virtual one the hypervisor taking the core away, only ever add time to a repetition,
/// so the shortest time is the robust estimate of the code's own speed (Chen & Revels
/// 2016, "Robust benchmarking in noisy environments", arXiv:1608.04295; Python's `timeit`
/// documentation). The thread's CPU time, which these figures used until session 10, does
/// not remove that noise: a core slowed by another tenant sharing it (its hyperthread
/// sibling, the caches) still counts as the thread's own time (`docs/performance.md`,
/// "Session 10").
pub fn fastest_rate(seconds: f64, run: impl FnMut() -> f64) -> f64 {
    let start = Instant::now();
    fastest_rate_on(|| start.elapsed().as_secs_f64(), seconds, run)
}

/// [`fastest_rate`] on the clock `now` [s].
fn fastest_rate_on(now: impl Fn() -> f64, seconds: f64, mut run: impl FnMut() -> f64) -> f64 {
    let begin = now();
    let mut best = 0.0_f64;
    loop {
        let t0 = now();
        let work = run();
        let dt = now() - t0;
        if dt > 0.0 {
            best = best.max(work / dt);
        }
        if now() - begin >= seconds {
            return best;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fastest_rate_is_that_of_the_shortest_repetition() {
        // repetitions of 3 units of work lasting 8, 2, 4, 8, … ms on a clock the runs move
        let clock = std::cell::Cell::new(0.0);
        let mut k = 0;
        let rate = fastest_rate_on(
            || clock.get(),
            0.05,
            || {
                clock.set(clock.get() + [8e-3, 2e-3, 4e-3][k % 3]);
                k += 1;
                3.0
            },
        );
        // until 50 ms: 8 + 2 + 4 + 8 + 2 + 4 + 8 + 2 + 4 + 8 = 50 ms, ten repetitions
        assert_eq!(k, 10);
        assert!((rate - 1500.0).abs() < 1e-9, "rate {rate} per s");
    }
}
