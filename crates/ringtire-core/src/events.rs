//! A condition that comes and goes during a run (a wheel off the ground), told as one
//! warning: when it first and last began, and how often.

/// Whether a condition holds now, and the times [s] it began: the first, the last and the
/// count.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct EventLog {
    holds: bool,
    first: Option<f64>,
    last: f64,
    count: usize,
}

impl EventLog {
    /// The condition holds (`holds`) at `t` [s]: an event if it did not before.
    pub fn note(&mut self, holds: bool, t: f64) {
        if holds && !self.holds {
            self.first.get_or_insert(t);
            self.last = t;
            self.count += 1;
        }
        self.holds = holds;
    }

    /// Whether the condition held at the last [`Self::note`].
    pub fn holds(&self) -> bool {
        self.holds
    }

    /// "`what` at t = … s", or "`what` N times, first at t = … s, last at t = … s";
    /// `None` if it never happened.
    pub fn message(&self, what: &str) -> Option<String> {
        let first = self.first?;
        Some(if self.count == 1 {
            format!("{what} at t = {first:.4} s")
        } else {
            format!(
                "{what} {} times, first at t = {first:.4} s, last at t = {:.4} s",
                self.count, self.last
            )
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_event_and_many() {
        let mut log = EventLog::default();
        log.note(false, 0.25);
        assert_eq!(log.message("x"), None);
        log.note(true, 0.5);
        log.note(true, 0.6); // still holding: the same event
        assert!(log.holds());
        assert_eq!(log.message("x").unwrap(), "x at t = 0.5000 s");
        log.note(false, 0.7);
        log.note(true, 0.75);
        log.note(false, 1.0);
        log.note(true, 1.25);
        assert_eq!(
            log.message("x").unwrap(),
            "x 3 times, first at t = 0.5000 s, last at t = 1.2500 s"
        );
    }
}
