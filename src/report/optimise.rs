//! What `optimise` prints: the JSON object of `docs/scenario-format.md` and a plain summary.

use crate::design::optimise::objective::Evaluated;
use crate::design::optimise::space::{Shape, Travel};
use crate::design::optimise::{Outcome, PresetResult};
use serde_json::{json, Value};
use std::io::{self, Write};

fn travel_json(t: Travel) -> Value {
    json!({ "outer": t.outer, "inner": t.inner })
}

/// A scheme's period, or `null` for one that never turns (as `compare` writes a static IMU's).
fn period_json(shape: &Shape) -> Value {
    if shape.turns > 0 {
        json!(shape.period_s)
    } else {
        Value::Null
    }
}

/// A scheme of the search: its steps, period, error and travel.
pub fn evaluated_json(e: &Evaluated) -> Value {
    json!({
        "steps": e.steps,
        "period_s": period_json(&e.shape),
        "max_position_error_m_rms": e.max_position_error_m_rms,
        "max_at_s": e.max_at_s,
        "final_position_error_m_rms": e.final_position_error_m_rms,
        "travel_deg": travel_json(e.travel_deg()),
        "turns_per_h": e.shape.turns_per_h(),
    })
}

fn preset_json(p: &PresetResult) -> Value {
    json!({
        "scheme": p.preset.name(),
        "max_position_error_m_rms": p.max_position_error_m_rms,
        "period_s": period_json(&p.shape),
        "travel_deg": travel_json(p.shape.travel_deg),
        "feasible": p.feasible,
    })
}

/// The `optimise` object.
pub fn optimise_json(name: &str, outcome: &Outcome) -> Value {
    let c = &outcome.constraints;
    let pareto: Vec<Value> = outcome
        .pareto
        .iter()
        .map(|(e, fronts)| {
            let mut v = evaluated_json(e);
            let names: Vec<&str> = [("travel", fronts.travel), ("period", fronts.period)]
                .into_iter()
                .filter_map(|(n, on)| on.then_some(n))
                .collect();
            v["fronts"] = json!(names);
            v
        })
        .collect();
    json!({
        "name": name,
        "objective": "max_position_error_m_rms",
        "best": evaluated_json(&outcome.best),
        "presets": outcome.presets.iter().map(preset_json).collect::<Vec<_>>(),
        "pareto": pareto,
        "constraints": {
            "max_excursion_deg": { "outer": c.max_excursion_deg[0], "inner": c.max_excursion_deg[1] },
            "max_rate_deg_s": c.max_rate_deg_s,
            "max_period_s": c.max_period_s,
            "max_turns_per_h": c.max_turns_per_h,
        },
        "search": {
            "evaluations": outcome.evaluations,
            "stopped_by": outcome.stop.name(),
            "seed": outcome.seed,
            "elapsed_s": outcome.elapsed_s,
        },
    })
}

/// The summary without `--json`: the best scheme against every preset.
pub fn write_optimise_summary(w: &mut dyn Write, name: &str, outcome: &Outcome) -> io::Result<()> {
    let b = &outcome.best;
    writeln!(w, "scenario: {name}")?;
    writeln!(
        w,
        "best scheme: {:.1} m largest rms position error ({} steps, period {:.1} s, travel outer {} / inner {} deg)",
        b.max_position_error_m_rms,
        b.steps.len(),
        b.period_s(),
        b.travel_deg().outer,
        b.travel_deg().inner
    )?;
    for p in &outcome.presets {
        writeln!(
            w,
            "  {:<14} {:>12.1} m{}",
            p.preset.name(),
            p.max_position_error_m_rms,
            if p.feasible {
                ""
            } else {
                "  (breaks the constraints)"
            }
        )?;
    }
    writeln!(
        w,
        "{} evaluations in {:.1} s, stopped by {} (seed {})",
        outcome.evaluations,
        outcome.elapsed_s,
        outcome.stop.name(),
        outcome.seed
    )
}
