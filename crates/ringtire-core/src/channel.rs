//! Channel metadata: the name and unit of a recorded signal or a packed state entry.

/// Name and SI unit of one scalar signal, e.g. `fz` in `N`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Channel {
    /// Dotted path, e.g. `tire.fl.belt.z` or `fz`.
    pub name: String,
    /// SI unit, e.g. `N`, `m/s`, `rad`, `-`.
    pub unit: &'static str,
}

impl Channel {
    /// A channel called `name` measured in `unit`.
    pub fn new(name: impl Into<String>, unit: &'static str) -> Self {
        Self {
            name: name.into(),
            unit,
        }
    }

    /// The CSV header form `name[unit]` of the output contract.
    pub fn header(&self) -> String {
        format!("{}[{}]", self.name, self.unit)
    }
}
