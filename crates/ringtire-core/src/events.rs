//! Repeated events of one kind during a run (a wheel leaving the ground), told as one
//! warning: when first and last, and how often.

/// The times [s] an event happened: the first, the last and the count.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct EventLog {
    first: Option<f64>,
    last: f64,
    count: usize,
}

impl EventLog {
    /// The event happened at `t` [s].
    pub fn record(&mut self, t: f64) {
        self.first.get_or_insert(t);
        self.last = t;
        self.count += 1;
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
        assert_eq!(log.message("x"), None);
        log.record(0.5);
        assert_eq!(log.message("x").unwrap(), "x at t = 0.5000 s");
        log.record(0.75);
        log.record(1.25);
        assert_eq!(
            log.message("x").unwrap(),
            "x 3 times, first at t = 0.5000 s, last at t = 1.2500 s"
        );
    }
}
