//! Scenario files and text: reading them (size and encoding first, then TOML, then the
//! rules), writing them, and finding the line a key is written on for the messages.

use super::error::{FieldError, ScenarioError};
use super::limits::MAX_SCENARIO_BYTES;
use super::spec::Scenario;

/// The bytes of a scenario file, refusing one larger than [`MAX_SCENARIO_BYTES`] before
/// reading it (a path to a disk image or `/dev/zero` must not fill memory).
pub fn read_scenario_bytes(path: &std::path::Path) -> Result<Vec<u8>, ScenarioError> {
    use std::io::Read;
    let name = path.display().to_string();
    let io = |e: std::io::Error| ScenarioError::Io {
        path: name.clone(),
        reason: e.to_string(),
    };
    let file = std::fs::File::open(path).map_err(io)?;
    let mut bytes = Vec::new();
    // One byte more than the limit tells "too large" from "exactly the limit" (metadata's
    // length is not enough: devices and pipes report 0).
    file.take(MAX_SCENARIO_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > MAX_SCENARIO_BYTES {
        let on_disk = std::fs::metadata(path).map_or(0, |m| m.len());
        return Err(ScenarioError::TooLarge {
            source_name: name,
            bytes: on_disk.max(bytes.len() as u64),
        });
    }
    Ok(bytes)
}

impl Scenario {
    /// Reads and validates a scenario file.
    pub fn from_file(path: &std::path::Path) -> Result<Self, ScenarioError> {
        let bytes = read_scenario_bytes(path)?;
        Self::from_bytes(&bytes, &path.display().to_string())
    }

    /// Parses and validates scenario bytes; `source_name` labels the messages.
    pub fn from_bytes(bytes: &[u8], source_name: &str) -> Result<Self, ScenarioError> {
        if bytes.len() as u64 > MAX_SCENARIO_BYTES {
            return Err(ScenarioError::TooLarge {
                source_name: source_name.to_owned(),
                bytes: bytes.len() as u64,
            });
        }
        let text = std::str::from_utf8(bytes).map_err(|e| ScenarioError::NotText {
            source_name: source_name.to_owned(),
            byte: e.valid_up_to(),
        })?;
        Self::from_toml_str(text, source_name)
    }

    /// Parses and validates scenario text; `source_name` labels the messages.
    pub fn from_toml_str(text: &str, source_name: &str) -> Result<Self, ScenarioError> {
        let deserializer = toml::Deserializer::new(text);
        let scenario: Scenario = serde_path_to_error::deserialize(deserializer)
            .map_err(|e| parse_error(text, source_name, e))?;
        scenario
            .validate()
            .map_err(|field| invalid_error(text, source_name, field))?;
        Ok(scenario)
    }

    /// The scenario as TOML text that [`Scenario::from_toml_str`] reads back to the same value.
    pub fn to_toml_string(&self) -> String {
        // Serialising plain numbers, strings and tables cannot fail; keep a readable fallback.
        toml::to_string_pretty(self).unwrap_or_else(|e| format!("# cannot write scenario: {e}\n"))
    }
}

/// A TOML syntax error, unknown key or wrong type, with its key path and line.
fn parse_error(
    text: &str,
    source_name: &str,
    e: serde_path_to_error::Error<toml::de::Error>,
) -> ScenarioError {
    let path = e.path().to_string();
    let inner = e.into_inner();
    let line = inner.span().map_or(0, |s| line_of_offset(text, s.start));
    let key = if path.is_empty() || path == "." {
        String::new()
    } else {
        format!("{path}: ")
    };
    ScenarioError::Parse {
        source_name: source_name.to_owned(),
        line,
        key,
        // Multi-line parser messages read better on one line of standard error.
        message: Some(
            inner
                .message()
                .lines()
                .map(str::trim)
                .filter(|l| !l.is_empty())
                .collect::<Vec<_>>()
                .join(": "),
        )
        .filter(|m| !m.is_empty())
        .unwrap_or_else(|| "not valid TOML".to_owned()),
    }
}

/// A value that breaks a rule, with the line its key is written on.
fn invalid_error(text: &str, source_name: &str, field: FieldError) -> ScenarioError {
    ScenarioError::Invalid {
        source_name: source_name.to_owned(),
        line: line_of_key(text, &field.key).unwrap_or(0),
        field,
    }
}

/// 1-based line of a byte offset.
fn line_of_offset(text: &str, offset: usize) -> usize {
    text.as_bytes()[..offset.min(text.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

/// 1-based line where a dotted key path (with `[i]` indices) is written, if it is in the file.
fn line_of_key(text: &str, key: &str) -> Option<usize> {
    use toml_edit::{Item, TableLike, Value};
    let doc = toml_edit::ImDocument::parse(text).ok()?;
    let mut table: &dyn TableLike = doc.as_table();
    let mut span = None;
    for segment in key.split('.') {
        let (name, index) = match segment.split_once('[') {
            Some((n, rest)) => (n, rest.trim_end_matches(']').parse::<usize>().ok()),
            None => (segment, None),
        };
        let Some((k, item)) = table.get_key_value(name) else {
            break;
        };
        span = k.span().or(span);
        let next: Option<&dyn TableLike> = match (item, index) {
            (Item::ArrayOfTables(a), Some(i)) => a.get(i).map(|t| {
                span = t.span().or(span.clone());
                t as &dyn TableLike
            }),
            (Item::Value(Value::Array(a)), Some(i)) => a.get(i).and_then(|v| {
                span = v.span().or(span.clone());
                v.as_inline_table().map(|t| t as &dyn TableLike)
            }),
            (item, None) => item.as_table_like(),
            _ => None,
        };
        match next {
            Some(t) => table = t,
            None => break,
        }
    }
    span.map(|s| line_of_offset(text, s.start))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::{SchemePreset, StepSpec};

    /// The tables and keys a written file holds at its top level and in `[scheme]`.
    fn written_keys(s: &Scenario) -> (Vec<String>, Vec<String>) {
        let table: toml::Table = toml::from_str(&s.to_toml_string()).expect("written TOML reads");
        let scheme = table
            .get("scheme")
            .and_then(toml::Value::as_table)
            .map(|t| t.keys().cloned().collect())
            .unwrap_or_default();
        (table.keys().cloned().collect(), scheme)
    }

    #[test]
    fn a_saved_file_leaves_out_zero_tables_and_a_presets_steps() {
        // Issue 16.12: the docs say zero tables are left out and `steps` is `custom`'s only.
        let mut s = Scenario::default();
        s.scheme.preset = SchemePreset::FourPosition;
        let (top, scheme) = written_keys(&s);
        for table in [
            "gyro_mounting_arcsec",
            "accel_mounting_arcsec",
            "gyro_bias_deg_h",
        ] {
            assert!(!top.iter().any(|k| k == table), "{table} in {top:?}");
        }
        assert!(!scheme.iter().any(|k| k == "steps"), "{scheme:?}");
        let back = Scenario::from_toml_str(&s.to_toml_string(), "saved").expect("reads back");
        assert_eq!(back, s);

        // A nonzero table and a custom scheme's steps are written, and read back the same.
        s.gyro_mounting_arcsec.xz = 2.5;
        s.scheme.preset = SchemePreset::Custom;
        s.scheme.steps = vec![StepSpec::Dwell { dwell_s: 10.0 }];
        let (top, scheme) = written_keys(&s);
        assert!(top.iter().any(|k| k == "gyro_mounting_arcsec"), "{top:?}");
        assert!(!top.iter().any(|k| k == "accel_mounting_arcsec"), "{top:?}");
        assert!(scheme.iter().any(|k| k == "steps"), "{scheme:?}");
        let back = Scenario::from_toml_str(&s.to_toml_string(), "saved").expect("reads back");
        assert_eq!(back, s);
    }
}
