//! The numbers the plots and readouts show, computed from a scenario with the public engine API.

use crate::engine::mounting::ARCSEC_PER_RAD;
use crate::engine::simulation::{
    cycle_periods, NavSample, PeriodAccumulations, Propagation, PropagationOptions,
    SimulationInput, SimulationOutput,
};
use crate::engine::strapdown::ExactRun;
pub use crate::engine::units::{M_PER_NMI, S_PER_H};
use crate::scenario::{FieldError, Scenario};

/// Navigation samples per run: plenty for a plot, cheap to draw.
pub const NAV_SAMPLES: usize = 2000;
/// Most period bars drawn; longer runs show every k-th period (they repeat anyway).
pub const MAX_PERIOD_BARS: usize = 1500;
/// Points per `eps^n` curve.
pub const EPS_POINTS: usize = 720;
/// How many periods the `eps^n` plot spans.
pub const EPS_WINDOW_PERIODS: f64 = 3.0;
/// The update rate of the app's exact strapdown, Hz: converged there to 1e-5 of the result
/// (`tests/engine/strapdown.rs`), and ten times faster than the command line's 100 Hz.
pub const APP_EXACT_RATE_HZ: f64 = 10.0;

/// How a run is computed, as the user chose.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RunOptions {
    /// Sample the navigation error only where a whole cycle ends
    /// ([`PropagationOptions::samples_at_cycle_ends`]), when the cycle is short.
    pub cycle_ends: bool,
    /// Also run the exact strapdown ([`crate::engine::strapdown`]) for its navigation error,
    /// drawn beside the linear model's.
    pub exact: bool,
}

/// One run: the engine's input and output for the current scenario.
pub struct Run {
    /// The engine's input.
    pub input: SimulationInput,
    /// The engine's output, [`NAV_SAMPLES`] samples.
    pub output: SimulationOutput,
    /// The scheme's cycle (s) when it returns to its start within an eighth of the Schuler
    /// period: the only case where sampling at cycle ends is offered.
    pub short_cycle_s: Option<f64>,
    /// Periods the scheme takes to come back to its start (1 for most schemes; 2 when a
    /// period leaves a gimbal half a turn away), if it does.
    pub cycle_periods: Option<usize>,
    /// [`whole_cycles_accumulation`] of the run: periods spanned, `int eps^n dt` (rad).
    pub whole_cycles: (usize, nalgebra::Vector3<f64>),
    /// The exact strapdown's navigation error, when asked for ([`RunOptions::exact`]).
    pub exact: Option<Vec<NavSample>>,
}

impl Run {
    /// Runs the engine on `scenario`; `cycle_ends` samples the navigation error only where a
    /// whole cycle ends (see [`PropagationOptions::samples_at_cycle_ends`]), and only when
    /// the cycle is short (see [`Run::short_cycle_s`]).
    pub fn compute(scenario: &Scenario, cycle_ends: bool) -> Result<Self, FieldError> {
        let options = RunOptions {
            cycle_ends,
            exact: false,
        };
        Self::compute_with(scenario, options)
    }

    /// [`Run::compute`] with every option.
    pub fn compute_with(scenario: &Scenario, options: RunOptions) -> Result<Self, FieldError> {
        Ok(PendingRun::start_with(scenario, options)?.finish())
    }
}

/// A [`Run`] part way through: the engine's walk ([`Propagation`]) in slices, so that a slow
/// run can be spread over frames (the web, which has no threads here) or stopped between
/// slices (a worker whose run was superseded), with its progress shown meanwhile.
pub struct PendingRun {
    input: SimulationInput,
    short_cycle_s: Option<f64>,
    cycle_periods: Option<usize>,
    propagation: Propagation,
    periods: PeriodAccumulations,
    /// The exact strapdown, once the linear run is walked, if asked for.
    exact: Option<ExactRun>,
    exact_asked: bool,
}

impl PendingRun {
    /// Work per slice ([`Propagation::advance`]): a few milliseconds natively, well under the
    /// browser's 50 ms frame in wasm.
    pub const SLICE_WORK: usize = 4096;

    /// The run of `scenario` at its start; `Err` names the field the engine cannot take.
    pub fn start(scenario: &Scenario, cycle_ends: bool) -> Result<Self, FieldError> {
        let options = RunOptions {
            cycle_ends,
            exact: false,
        };
        Self::start_with(scenario, options)
    }

    /// [`PendingRun::start`] with every option.
    pub fn start_with(scenario: &Scenario, options: RunOptions) -> Result<Self, FieldError> {
        let cycle_ends = options.cycle_ends;
        let input = scenario.to_input()?;
        let short_cycle_s = short_cycle_s(&input);
        let cycle_periods = cycle_periods(&input.scheme);
        let propagation_options = PropagationOptions {
            samples_at_cycle_ends: cycle_ends && short_cycle_s.is_some(),
            ..Default::default()
        };
        let propagation = Propagation::new(&input, NAV_SAMPLES, propagation_options);
        Ok(Self {
            input,
            short_cycle_s,
            cycle_periods,
            propagation,
            periods: PeriodAccumulations::default(),
            exact: None,
            exact_asked: options.exact,
        })
    }

    /// Walks on by about `work` units ([`Propagation::advance`], then the exact run's steps,
    /// [`ExactRun::advance`]); whether the run is complete.
    pub fn advance(&mut self, work: usize) -> bool {
        if !self.propagation.advance(&mut self.periods, work) {
            return false;
        }
        if !self.exact_asked {
            return true;
        }
        let input = &self.input;
        self.exact
            .get_or_insert_with(|| ExactRun::new(input, APP_EXACT_RATE_HZ, NAV_SAMPLES))
            .advance(work)
    }

    /// How far the run is, 0 to 1 (with the exact run, the linear one is its first tenth).
    pub fn fraction_done(&self) -> f64 {
        let linear = self.propagation.fraction_done();
        if !self.exact_asked {
            return linear;
        }
        let exact = self.exact.as_ref().map_or(0.0, ExactRun::fraction_done);
        0.1 * linear + 0.9 * exact
    }

    /// The linear run's series so far, as the plots draw them while the rest computes
    /// ([`Coverage::Computing`] up to the last sample taken).
    pub fn partial_plotted(&self) -> Plotted {
        let samples = self.propagation.samples_so_far();
        let input = &self.input;
        let mut plotted = Plotted::from_parts(&SeriesParts {
            period_s: input.scheme.period_s(),
            rotates: input.scheme.turns(),
            cycle: self.cycle_periods.unwrap_or(1),
            closed_form_period_rad: input.closed_form_period_integral(),
            periods: &self.periods,
            samples,
        });
        plotted.coverage = Coverage::Computing {
            computed_s: samples.last().map_or(0.0, |s| s.t_s),
        };
        plotted
    }

    /// Walks what is left and gives the run.
    pub fn finish(mut self) -> Run {
        let exact = self.exact_asked.then(|| {
            self.exact
                .take()
                .unwrap_or_else(|| ExactRun::new(&self.input, APP_EXACT_RATE_HZ, NAV_SAMPLES))
                .finish()
        });
        let streamed = self.propagation.finish(&mut self.periods);
        let output = SimulationOutput::from_parts(streamed, self.periods);
        let whole_cycles = whole_cycles_accumulation(&output, self.cycle_periods.unwrap_or(1));
        Run {
            whole_cycles,
            input: self.input,
            output,
            short_cycle_s: self.short_cycle_s,
            cycle_periods: self.cycle_periods,
            exact,
        }
    }
}

/// The scheme's cycle (s) if it returns to its start within an eighth of the Schuler period,
/// the longest cycle whose ends still sample the Schuler oscillation finely enough.
fn short_cycle_s(input: &SimulationInput) -> Option<f64> {
    let cycle_s = cycle_periods(&input.scheme)? as f64 * input.scheme.period_s();
    (cycle_s * 8.0 <= input.earth().schuler_period_s()).then_some(cycle_s)
}

/// The series the plots show, in the plots' units: a read-only view for tests and export.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Plotted {
    /// The scheme period, s.
    pub period_s: f64,
    /// Whether the scheme turns at all (a static IMU has no period to accumulate over).
    pub rotates: bool,
    /// `eps^n` (deg/h) over the window `[t_s, E, N, U]`.
    pub eps_n_deg_h: Vec<[f64; 4]>,
    /// `int eps^n dt` over period k (arcsec) as `[k, E, N, U]`, every `period_stride`-th period.
    pub period_accumulation_arcsec: Vec<[f64; 4]>,
    /// Periods between two drawn period bars (1: all drawn).
    pub period_stride: usize,
    /// Periods the scheme takes to come back to its start ([`Run::cycle_periods`]; 1 when it
    /// is back after every period, or never): the period plot draws each period of a short
    /// cycle apart.
    pub cycle_periods: usize,
    /// Eq. (17), arcsec, where it applies.
    pub closed_form_arcsec: Option<[f64; 3]>,
    /// Navigation attitude error `phi` (arcsec) as `[t_h, E, N, U]`.
    pub phi_arcsec: Vec<[f64; 4]>,
    /// The paper's accumulated error angle `int_0^t eps^n dt` (arcsec) as `[t_h, E, N, U]`.
    pub accumulated_arcsec: Vec<[f64; 4]>,
    /// Horizontal position error (m) as `[t_h, m]`.
    pub position_error_m: Vec<[f64; 2]>,
    /// The exact strapdown's `phi` (arcsec) as `[t_h, E, N, U]`; empty without it.
    pub exact_phi_arcsec: Vec<[f64; 4]>,
    /// The exact strapdown's position error (m) as `[t_h, m]`; empty without it.
    pub exact_position_error_m: Vec<[f64; 2]>,
    /// How much of the run the series hold (all of it, but while a run computes or after it
    /// was cancelled).
    pub coverage: Coverage,
    /// How much of the run the exact strapdown's series hold while they compute (after the
    /// linear run's); [`Coverage::Whole`] when they are complete or not asked for.
    pub exact_coverage: Coverage,
}

/// How much of the run the plotted series hold.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Coverage {
    /// All of it.
    #[default]
    Whole,
    /// Up to `computed_s` (s); the rest is still computing.
    Computing {
        /// The time the series reach, s.
        computed_s: f64,
    },
    /// Up to `computed_s` (s): the run was cancelled there.
    Cancelled {
        /// The time the series reach, s.
        computed_s: f64,
    },
}

impl Coverage {
    /// The time the series reach, s, when they stop before the end of the run.
    pub fn computed_s(self) -> Option<f64> {
        match self {
            Coverage::Whole => None,
            Coverage::Computing { computed_s } | Coverage::Cancelled { computed_s } => {
                Some(computed_s)
            }
        }
    }
}

/// What the plotted series are made of: a complete run's parts, or those of a run part way
/// through ([`PendingRun::partial_plotted`]).
pub struct SeriesParts<'a> {
    /// The scheme period, s.
    pub period_s: f64,
    /// Whether the scheme turns.
    pub rotates: bool,
    /// Periods the scheme takes to come back to its start (1 when never).
    pub cycle: usize,
    /// Eq. (17), rad, where it applies.
    pub closed_form_period_rad: Option<nalgebra::Vector3<f64>>,
    /// `int eps^n dt` over each whole period so far, rad.
    pub periods: &'a PeriodAccumulations,
    /// The navigation samples so far.
    pub samples: &'a [NavSample],
}

impl Plotted {
    /// The run-wide series (everything but the `eps^n` window).
    pub fn from_run(run: &Run) -> Self {
        let out = &run.output;
        let mut plotted = Self::from_parts(&SeriesParts {
            period_s: out.period_s,
            rotates: out.rotation_period_s.is_some(),
            cycle: run.cycle_periods.unwrap_or(1),
            closed_form_period_rad: out.closed_form_period_rad,
            periods: &out.periods,
            samples: &out.samples,
        });
        plotted.set_exact(run.exact.as_deref().unwrap_or_default());
        plotted
    }

    /// The run-wide series of `parts` (no exact strapdown, the whole run covered).
    pub fn from_parts(parts: &SeriesParts<'_>) -> Self {
        let count = parts.periods.len();
        let stride = period_stride(count, parts.cycle);
        let period_accumulation_arcsec = (0..count)
            .step_by(stride)
            .filter_map(|k| parts.periods.get(k).map(|v| (k, v * ARCSEC_PER_RAD)))
            .map(|(k, v)| [k as f64 + 1.0, v.x, v.y, v.z])
            .collect();
        let samples = parts.samples;
        Self {
            period_s: parts.period_s,
            rotates: parts.rotates,
            eps_n_deg_h: Vec::new(),
            period_accumulation_arcsec,
            period_stride: stride,
            cycle_periods: parts.cycle,
            closed_form_arcsec: parts
                .closed_form_period_rad
                .map(|v| (v * ARCSEC_PER_RAD).into()),
            phi_arcsec: samples
                .iter()
                .map(|s| enu_row(s.t_s, s.state.phi_n * ARCSEC_PER_RAD))
                .collect(),
            accumulated_arcsec: samples
                .iter()
                .map(|s| enu_row(s.t_s, s.state.eps_integral_n * ARCSEC_PER_RAD))
                .collect(),
            position_error_m: samples
                .iter()
                .map(|s| [s.t_s / S_PER_H, s.position_error_m])
                .collect(),
            exact_phi_arcsec: Vec::new(),
            exact_position_error_m: Vec::new(),
            coverage: Coverage::Whole,
            exact_coverage: Coverage::Whole,
        }
    }

    /// The exact strapdown's series from its `samples` (none: no overlay).
    pub fn set_exact(&mut self, samples: &[NavSample]) {
        self.exact_phi_arcsec = samples
            .iter()
            .map(|s| enu_row(s.t_s, s.state.phi_n * ARCSEC_PER_RAD))
            .collect();
        self.exact_position_error_m = samples
            .iter()
            .map(|s| [s.t_s / S_PER_H, s.position_error_m])
            .collect();
    }

    /// The series of a run that has just started computing: none yet, but what the scheme
    /// says (its period, whether it turns, eq. 17), so that no plot says "static IMU" about
    /// a scheme that turns.
    pub fn computing(input: &SimulationInput) -> Self {
        let mut plotted = Self::from_parts(&SeriesParts {
            period_s: input.scheme.period_s(),
            rotates: input.scheme.turns(),
            cycle: cycle_periods(&input.scheme).unwrap_or(1),
            closed_form_period_rad: input.closed_form_period_integral(),
            periods: &PeriodAccumulations::default(),
            samples: &[],
        });
        plotted.coverage = Coverage::Computing { computed_s: 0.0 };
        plotted
    }

    /// Fills the `eps^n` window starting at `t0_s`.
    pub fn set_eps_window(&mut self, input: &SimulationInput, t0_s: f64) {
        let span = (self.period_s * EPS_WINDOW_PERIODS).min(input.duration_s.max(1.0));
        let deg_h = 180.0 / std::f64::consts::PI * S_PER_H;
        self.eps_n_deg_h = input
            .eps_n_series(t0_s, t0_s + span, EPS_POINTS)
            .into_iter()
            .map(|(t, e)| [t, e.x * deg_h, e.y * deg_h, e.z * deg_h])
            .collect();
    }
}

/// A time (s) and an E N U vector as a plotted row `[t_h, E, N, U]`.
fn enu_row(t_s: f64, v: nalgebra::Vector3<f64>) -> [f64; 4] {
    [t_s / S_PER_H, v.x, v.y, v.z]
}

/// Periods between two drawn period bars: enough to keep [`MAX_PERIOD_BARS`], and coprime
/// with the scheme's cycle of `cycle` periods. A stride that is a multiple of the cycle draws
/// the same period of every cycle (a scheme back at its start every two periods drew flat
/// lines where the periods alternate).
pub fn period_stride(count: usize, cycle: usize) -> usize {
    let mut stride = count.div_ceil(MAX_PERIOD_BARS).max(1);
    if stride > 1 {
        while gcd(stride, cycle.max(1)) != 1 {
            stride += 1;
        }
    }
    stride
}

fn gcd(a: usize, b: usize) -> usize {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

/// `int eps^n dt` over the whole cycles of the run (rad), with the number of periods they
/// span: the value at the last time the scheme was back at its start.
pub fn whole_cycles_accumulation(
    out: &SimulationOutput,
    cycle: usize,
) -> (usize, nalgebra::Vector3<f64>) {
    let cycle = cycle.max(1);
    let periods = out.periods.len() / cycle * cycle;
    // In closed form for a scheme that never returns: millions of periods cost microseconds.
    (periods, out.periods.sum_first(periods))
}

/// Where the `eps^n` window starts so that it shows time `t_s`: the first periods at the
/// start, then one period before the current one.
pub fn eps_window_start_s(period_s: f64, duration_s: f64, t_s: f64) -> f64 {
    if period_s <= 0.0 || !t_s.is_finite() {
        return 0.0;
    }
    let k = (t_s / period_s).floor() - 1.0;
    let last_start = (duration_s - period_s * EPS_WINDOW_PERIODS).max(0.0);
    (k.max(0.0) * period_s).min(last_start)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_period_stride_never_skips_the_same_period_of_every_cycle() {
        assert_eq!(period_stride(100, 2), 1);
        // 1620 periods of 160 s (72 h) used to draw every 2nd: only period 1 of each cycle.
        let stride = period_stride(1620, 2);
        assert!(stride > 1 && stride % 2 == 1, "{stride}");
        assert!(1620usize.div_ceil(stride) <= MAX_PERIOD_BARS);
        assert_eq!(period_stride(43_200, 1), 29);
        assert_eq!(gcd(period_stride(43_200, 29), 29), 1);
    }
}
