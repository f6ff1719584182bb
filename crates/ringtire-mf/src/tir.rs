//! Lexical reading of the TeimOrbit / TYDEX property syntax (`ecosystem.md` §1.2):
//! `[SECTION]` lines, `KEY = value` lines, quoted strings, Fortran numbers, `$` and `!`
//! comments, LF, CRLF or CR endings, and table sections whose rows are plain numbers
//! (`[SHAPE]`, `[DEFLECTION_LOAD_CURVE]`, `[BOTTOMING_CURVE]`) under a `{col col}` header.
//! Meaning (units, defaults, scoping) is applied in [`crate::params`].

use crate::error::TirError;

/// A value as written in the file.
#[derive(Debug, Clone, PartialEq)]
pub enum RawValue {
    /// A number (Fortran `D` exponents accepted).
    Number(f64),
    /// A quoted string, or an unquoted word that is not a number.
    Text(String),
}

/// One `KEY = value` line.
#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    /// The section it is in (upper case, without brackets; empty before the first one).
    pub section: String,
    /// The key (upper case).
    pub key: String,
    /// The value.
    pub value: RawValue,
    /// The value text (unquoted), kept to report a bad number at the point of use.
    pub text: String,
    /// 1-based line.
    pub line: usize,
    /// 1-based column where the value starts.
    pub column: usize,
}

/// A section made of rows of numbers.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Table {
    /// Section name (upper case, without brackets).
    pub section: String,
    /// Column names from the `{...}` header line (empty if there was none).
    pub columns: Vec<String>,
    /// The rows, in file units.
    pub rows: Vec<Vec<f64>>,
    /// 1-based line of the section header.
    pub line: usize,
}

/// A property file split into entries and tables, in file order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Document {
    /// All `KEY = value` lines.
    pub entries: Vec<Entry>,
    /// All table sections.
    pub tables: Vec<Table>,
    /// Every section header, with its 1-based line.
    pub sections: Vec<(String, usize)>,
}

/// Sections whose body is rows of numbers.
pub const TABLE_SECTIONS: [&str; 3] = ["SHAPE", "DEFLECTION_LOAD_CURVE", "BOTTOMING_CURVE"];

/// Parses a Fortran-style number: `5.6519e+005`, `4E-05`, `1.5D3`, `.5`, `-3`.
pub fn parse_number(text: &str) -> Option<f64> {
    let t = text.trim();
    if t.is_empty()
        || !t.bytes().all(|b| {
            b.is_ascii_digit() || matches!(b, b'.' | b'+' | b'-' | b'e' | b'E' | b'd' | b'D')
        })
    {
        return None;
    }
    let v: f64 = t.replace(['d', 'D'], "e").parse().ok()?;
    v.is_finite().then_some(v)
}

/// 1-based character column of byte offset `byte` in `line`.
fn column(line: &str, byte: usize) -> usize {
    line[..byte].chars().count() + 1
}

/// Splits `text` into entries and tables. `origin` names the file in errors.
pub fn parse(text: &str, origin: &str) -> Result<Document, TirError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut doc = Document::default();
    let mut section = String::new();
    let mut table: Option<usize> = None;
    // LF or CRLF; a file with no LF at all ends its lines with CR alone (classic Mac OS)
    let separator = if text.contains('\n') { '\n' } else { '\r' };
    for (index, raw) in text.split(separator).enumerate() {
        let line_no = index + 1;
        let line = raw.strip_suffix('\r').unwrap_or(raw);
        let trimmed = line.trim();
        if trimmed.is_empty() || trimmed.starts_with('$') || trimmed.starts_with('!') {
            continue;
        }
        let indent = line.len() - line.trim_start().len();
        let syntax = |col: usize, message: String| TirError::Syntax {
            origin: origin.to_string(),
            line: line_no,
            column: col,
            message,
        };
        if let Some(rest) = trimmed.strip_prefix('[') {
            let Some(end) = rest.find(']') else {
                return Err(syntax(
                    column(line, indent),
                    "section header without `]`".into(),
                ));
            };
            let after = rest[end + 1..].trim();
            if !(after.is_empty() || after.starts_with('$') || after.starts_with('!')) {
                return Err(syntax(
                    column(line, indent + end + 2),
                    format!("unexpected text after section header: `{after}`"),
                ));
            }
            section = rest[..end].trim().to_ascii_uppercase();
            if section.is_empty() {
                return Err(syntax(
                    column(line, indent),
                    "empty section name `[]`".into(),
                ));
            }
            doc.sections.push((section.clone(), line_no));
            table = if TABLE_SECTIONS.contains(&section.as_str()) {
                doc.tables.push(Table {
                    section: section.clone(),
                    line: line_no,
                    ..Table::default()
                });
                Some(doc.tables.len() - 1)
            } else {
                None
            };
            continue;
        }
        if let Some(t) = table {
            let body = strip_comment(trimmed);
            if let Some(header) = body.strip_prefix('{') {
                let Some(end) = header.find('}') else {
                    return Err(syntax(
                        column(line, indent),
                        "table header without `}`".into(),
                    ));
                };
                doc.tables[t].columns = header[..end]
                    .split_whitespace()
                    .map(str::to_ascii_lowercase)
                    .collect();
                continue;
            }
            if !body.contains('=') {
                let mut row = Vec::new();
                let mut offset = indent;
                for word in body.split_whitespace() {
                    let at = line[offset..].find(word).map_or(offset, |p| p + offset);
                    offset = at + word.len();
                    match parse_number(word) {
                        Some(v) => row.push(v),
                        None => {
                            return Err(syntax(
                                column(line, at),
                                format!("[{section}] table row: expected a number, found `{word}`"),
                            ));
                        }
                    }
                }
                let width = doc.tables[t]
                    .columns
                    .len()
                    .max(doc.tables[t].rows.first().map_or(0, Vec::len));
                if width > 0 && row.len() != width {
                    return Err(syntax(
                        column(line, indent),
                        format!(
                            "[{section}] table row has {} values, expected {width}",
                            row.len()
                        ),
                    ));
                }
                doc.tables[t].rows.push(row);
                continue;
            }
        }
        let Some(eq) = line.find('=') else {
            return Err(syntax(
                column(line, indent),
                format!("expected `KEY = value`, found `{trimmed}`"),
            ));
        };
        let key = line[..eq].trim();
        if key.is_empty() || !key.bytes().all(|b| b.is_ascii_alphanumeric() || b == b'_') {
            return Err(syntax(
                column(line, indent),
                format!("invalid key `{key}` before `=`"),
            ));
        }
        if section.is_empty() {
            return Err(syntax(
                column(line, indent),
                format!("key {key} before the first [SECTION]"),
            ));
        }
        let key = key.to_ascii_uppercase();
        let after = &line[eq + 1..];
        let value_start = eq + 1 + (after.len() - after.trim_start().len());
        let rest = &line[value_start..];
        let (value, text) = if let Some(q) = rest.chars().next().filter(|c| *c == '\'' || *c == '"')
        {
            let Some(close) = rest[1..].find(q) else {
                return Err(TirError::UnterminatedString {
                    origin: origin.to_string(),
                    line: line_no,
                    column: column(line, value_start),
                    key,
                });
            };
            let inner = rest[1..1 + close].to_string();
            let tail = rest[close + 2..].trim();
            if !(tail.is_empty() || tail.starts_with('$') || tail.starts_with('!')) {
                return Err(syntax(
                    column(line, value_start + close + 2),
                    format!("key {key}: unexpected text after the quoted value: `{tail}`"),
                ));
            }
            (RawValue::Text(inner.clone()), inner)
        } else {
            let body = strip_comment(rest).trim();
            if body.is_empty() {
                return Err(syntax(
                    column(line, value_start),
                    format!("key {key}: missing value after `=`"),
                ));
            }
            match parse_number(body) {
                Some(v) => (RawValue::Number(v), body.to_string()),
                None => (RawValue::Text(body.to_string()), body.to_string()),
            }
        };
        doc.entries.push(Entry {
            section: section.clone(),
            key,
            value,
            text,
            line: line_no,
            column: column(line, value_start),
        });
    }
    Ok(doc)
}

/// The part of `s` before a trailing `$` or `!` comment.
fn strip_comment(s: &str) -> &str {
    s.find(['$', '!']).map_or(s, |i| &s[..i])
}
