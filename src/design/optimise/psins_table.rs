//! The text of a PSINS turntable table: the `rotparas` rows that PSINS's `attrottt` reads
//! (`base/imu/attrottt.m` of github.com/WangShanpeng/PSINS), with the angle in degrees as its
//! demos write them before `paras(:,5) = paras(:,5)*glv.deg`:
//!
//! ```text
//! % k  Ubx Uby Ubz  angle_deg  T  T0  T1
//!   1   0   0   1     180     10  10  10
//! ```
//!
//! Row `k`: a turn by `angle_deg` about the body axis `Ub` (any length: `attrottt` normalises it)
//! lasting `T` s, after a dwell of `T0` s and followed by one of `T1` s. Columns 7 and 8 may be
//! left out: then `T0 = 10` and `T1 = T0`, as `attrottt` fills them. Numbers are separated by
//! spaces, commas or semicolons (a MATLAB matrix's rows pasted as they are); blank lines and
//! lines starting with `%` are skipped, and a `%` later in a line starts a comment.

use nalgebra::Vector3;
use std::fmt::Write as _;

/// `attrottt`'s dwell when a row leaves out `T0`, s.
pub const DEFAULT_DWELL_S: f64 = 10.0;

/// One row of a table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Row {
    /// The row's first column (an index; not read).
    pub k: f64,
    /// The body axis of the turn (not normalised).
    pub axis: Vector3<f64>,
    /// The turn, deg (the sign is the direction, right-handed about `axis`).
    pub angle_deg: f64,
    /// How long the turn lasts, s.
    pub t_s: f64,
    /// The dwell before it, s.
    pub t0_s: f64,
    /// The dwell after it, s.
    pub t1_s: f64,
}

/// Where a row stands in its file: for errors that name it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RowPlace {
    /// 1-based among the table's rows.
    pub row: usize,
    /// 1-based line of the file.
    pub line: usize,
}

impl std::fmt::Display for RowPlace {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "row {} (line {})", self.row, self.line)
    }
}

/// The rows of a table, each with its place; an error names the row and what is wrong.
pub fn parse(text: &str) -> Result<Vec<(RowPlace, Row)>, String> {
    let mut rows = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let content = line.split('%').next().unwrap_or("").trim();
        if content.is_empty() {
            continue;
        }
        let place = RowPlace {
            row: rows.len() + 1,
            line: i + 1,
        };
        rows.push((place, parse_row(place, content)?));
    }
    if rows.is_empty() {
        return Err("the table has no rows (k Ubx Uby Ubz angle_deg T [T0 [T1]])".into());
    }
    Ok(rows)
}

fn parse_row(place: RowPlace, content: &str) -> Result<Row, String> {
    let mut v = Vec::with_capacity(8);
    for token in content
        .split(|c: char| c.is_whitespace() || c == ',' || c == ';')
        .filter(|t| !t.is_empty())
    {
        match token.parse::<f64>() {
            Ok(x) if x.is_finite() => v.push(x),
            _ => {
                return Err(format!(
                    "{place}: \"{token}\" is not a number (write the table's numbers out: a demo's RT, ST or glv.deg are MATLAB variables)"
                ))
            }
        }
    }
    if !(6..=8).contains(&v.len()) {
        return Err(format!(
            "{place}: {} numbers; a row is k Ubx Uby Ubz angle_deg T, then T0 and T1 if given",
            v.len()
        ));
    }
    let t0_s = v.get(6).copied().unwrap_or(DEFAULT_DWELL_S);
    Ok(Row {
        k: v[0],
        axis: Vector3::new(v[1], v[2], v[3]),
        angle_deg: v[4],
        t_s: v[5],
        t0_s,
        t1_s: v.get(7).copied().unwrap_or(t0_s),
    })
}

/// `x` as the whole number it is but for rounding (a body axis's `6e-17` is 0).
fn tidy(x: f64) -> f64 {
    let r = x.round();
    let t = if (x - r).abs() < 1e-12 { r } else { x };
    // No "-0" in a table.
    if t == 0.0 {
        0.0
    } else {
        t
    }
}

/// The rows as a table, all eight columns, after `header` (each of its lines a `%` comment).
pub fn format(header: &str, rows: &[Row]) -> String {
    let mut out = String::new();
    for line in header.lines() {
        let _ = writeln!(out, "% {line}");
    }
    let _ = writeln!(out, "% k Ubx Uby Ubz angle_deg T T0 T1");
    for r in rows {
        let _ = writeln!(
            out,
            "{} {} {} {} {} {} {} {}",
            r.k,
            tidy(r.axis.x),
            tidy(r.axis.y),
            tidy(r.axis.z),
            r.angle_deg,
            r.t_s,
            r.t0_s,
            r.t1_s
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_parse_with_defaults_comments_and_commas() {
        let rows = parse("% header\n\n 1  0,0,1, 180, 20, 5, 6  % 8\n2 1 0 0 -90 10\n").unwrap();
        assert_eq!(rows.len(), 2);
        assert_eq!(rows[0].0, RowPlace { row: 1, line: 3 });
        assert_eq!(rows[0].1.axis, Vector3::new(0.0, 0.0, 1.0));
        assert_eq!((rows[0].1.t0_s, rows[0].1.t1_s), (5.0, 6.0));
        assert_eq!((rows[1].1.t0_s, rows[1].1.t1_s), (10.0, 10.0));
        let e = parse("1 0 0 1 180 RT ST ST\n").unwrap_err();
        assert!(e.contains("row 1 (line 1)") && e.contains("\"RT\""), "{e}");
        let e = parse("1 0 0 1 180\n").unwrap_err();
        assert!(e.contains("5 numbers"), "{e}");
        let text = format("a table", &[rows[0].1]);
        assert_eq!(parse(&text).unwrap()[0].1, rows[0].1);
    }
}
