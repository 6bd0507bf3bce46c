//! Lessons that walk through the paper: each a scenario from `assets/scenarios/` (embedded, so
//! the web build has them) and a short text with its equation and the numbers the screen shows.
//!
//! Each number of a text lives once, in its lesson's [`Lesson::figures`] table, as the text
//! shows it; the text ([`Lesson::template`]) names it by a placeholder (`{pos_24h_km}`) and
//! [`Lesson::text`] fills them in. `tests/gui/lessons.rs` reads the same table by name: a
//! number that follows from an equation (`2π × 10 ppm = 12.96"`) is computed there from the
//! equation, the engine is checked against the equation and the figure against the result
//! rounded as shown; the other numbers are regression values of the engine
//! (`rins-explorer simulate FILE --json`), each checked to round to its figure
//! (`|engine − value| ≤ half a unit of the last shown digit`). The scenarios' own parameters
//! (rates, biases, angles) are written in the texts directly.
//!
//! A figure that quotes a plotted value of the lesson's own run says where it sits
//! ([`Figure::at`], [`Mark`]): the presenting mode marks it there (`plots/marks.rs`), and
//! `tests/gui/present.rs` checks each mark against the curve it quotes.

use crate::scenario::{Scenario, ScenarioError};

/// A unit of length a lesson quotes a position error in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Length {
    /// Metres.
    M,
    /// Kilometres.
    Km,
}

impl Length {
    /// Metres in one unit.
    pub fn metres(self) -> f64 {
        match self {
            Length::M => 1.0,
            Length::Km => 1000.0,
        }
    }

    /// The unit's symbol.
    pub fn symbol(self) -> &'static str {
        match self {
            Length::M => "m",
            Length::Km => "km",
        }
    }
}

/// Where on the plots a figure of the text sits: the point whose value it quotes (the
/// presenting mode marks it there).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Mark {
    /// The period plot: the accumulation of component `component` (0 E, 1 N, 2 U) over period
    /// `period` (from 1), arcsec.
    Period {
        /// 0 E, 1 N, 2 U.
        component: usize,
        /// The period, from 1.
        period: usize,
    },
    /// The angle plot: `∫ε^n dt` of component `component` at `t_h` hours, arcsec.
    Accumulated {
        /// 0 E, 1 N, 2 U.
        component: usize,
        /// The time, h.
        t_h: f64,
    },
    /// The position plot at `t_h` hours, the figure in `unit`.
    Position {
        /// The time, h.
        t_h: f64,
        /// The figure's unit.
        unit: Length,
    },
}

/// A figure read in a view the presenting mode hides (the Error budget): what it is, so that
/// presenting lists it beside the text (`panels/present.rs`) rather than leave the teacher to
/// quote a number nobody sees.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Quote {
    /// Where the number is read and what it is, the list's heading: "Error budget: rms
    /// position error after 24 h".
    pub source: &'static str,
    /// Which case of the text it is, the row's name: "tau = 10 h, turning".
    pub case: &'static str,
    /// The figure's unit: "m".
    pub unit: &'static str,
}

/// One number of a lesson's text, as the text shows it, and where it sits on the plots when
/// it quotes a plotted value of the lesson's own run (or where else it is read).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Figure {
    /// The placeholder's name in the template: `{name}`.
    pub name: &'static str,
    /// The number exactly as the text shows it, e.g. `"0.518"`, `"−54.6"` (Unicode minus),
    /// `"+2.6"`, `"90 460"`, `"2.6e-4"`.
    pub shown: &'static str,
    /// The point of the plots the figure quotes, if it quotes one.
    pub mark: Option<Mark>,
    /// The view presenting hides that the figure is read in, if it is one's.
    pub quote: Option<Quote>,
}

impl Figure {
    /// A figure named `name`, shown as `shown`, marked nowhere.
    pub const fn new(name: &'static str, shown: &'static str) -> Self {
        Self {
            name,
            shown,
            mark: None,
            quote: None,
        }
    }

    /// The figure marked at `mark` on the plots.
    pub const fn at(self, mark: Mark) -> Self {
        Self {
            mark: Some(mark),
            ..self
        }
    }

    /// The figure read in a hidden view, as `quote` says.
    pub const fn quoted(self, quote: Quote) -> Self {
        Self {
            quote: Some(quote),
            ..self
        }
    }

    /// The shown text in Rust's float syntax: Unicode minus as `-`, spaces (normal, thin,
    /// no-break) and a leading `+` dropped.
    fn plain(&self) -> String {
        let mut s: String = self
            .shown
            .chars()
            .filter(|c| !matches!(c, ' ' | '\u{2009}' | '\u{202F}' | '\u{00A0}'))
            .map(|c| if c == '−' { '-' } else { c })
            .collect();
        if s.starts_with('+') {
            s.remove(0);
        }
        s
    }

    /// The shown number's value (NaN if it is not a number).
    pub fn value(&self) -> f64 {
        self.plain().parse().unwrap_or(f64::NAN)
    }

    /// Half a unit of the last shown digit: 0.0005 for `"0.518"`, 0.5 for `"249"`, 5e-6 for
    /// `"2.6e-4"`. A value rounds to the figure when it is within this of [`Self::value`].
    pub fn half_step(&self) -> f64 {
        let plain = self.plain();
        let (mantissa, exponent) = match plain.find(['e', 'E']) {
            Some(i) => (&plain[..i], plain[i + 1..].parse::<i32>().unwrap_or(0)),
            None => (plain.as_str(), 0),
        };
        let decimals = mantissa.find('.').map_or(0, |i| mantissa.len() - i - 1);
        let decimals = i32::try_from(decimals).unwrap_or(i32::MAX);
        0.5 * 10f64.powi(exponent.saturating_sub(decimals))
    }
}

/// One lesson.
#[derive(Clone, Copy, Debug)]
pub struct Lesson {
    /// Short title, shown in the list.
    pub title: &'static str,
    /// The scenario file's name under `assets/scenarios/`.
    pub file: &'static str,
    /// The scenario file's text.
    pub toml: &'static str,
    /// The equation the lesson is about.
    pub equation: &'static str,
    /// What to look at, with a `{name}` placeholder for each number of [`Self::figures`];
    /// [`Self::text`] fills them in.
    pub template: &'static str,
    /// The numbers of the text, as it shows them.
    pub figures: &'static [Figure],
}

impl Lesson {
    /// The lesson's stable id, carried by links (`&lesson=<id>`) and stored views: its file's
    /// stem, e.g. `sec3_3_skew_dual_axis` (a place in the list would change with the list).
    pub fn id(&self) -> &'static str {
        self.file.strip_suffix(".toml").unwrap_or(self.file)
    }

    /// The lesson's scenario.
    pub fn scenario(&self) -> Result<Scenario, ScenarioError> {
        Scenario::from_toml_str(self.toml, self.file)
    }

    /// The figure named `name`.
    pub fn figure(&self, name: &str) -> Option<&'static Figure> {
        self.figures.iter().find(|f| f.name == name)
    }

    /// What to look at, with the numbers the screen shows: the template with each `{name}`
    /// replaced by its figure (a placeholder without one is left as it is).
    pub fn text(&self) -> String {
        let mut out = String::with_capacity(self.template.len());
        let mut rest = self.template;
        while let Some(open) = rest.find('{') {
            out.push_str(&rest[..open]);
            let after = &rest[open + 1..];
            match after.find('}') {
                Some(close) => {
                    let name = &after[..close];
                    match self.figure(name) {
                        Some(f) => out.push_str(f.shown),
                        None => out.push_str(&rest[open..open + close + 2]),
                    }
                    rest = &after[close + 1..];
                }
                None => {
                    out.push_str(&rest[open..]);
                    rest = "";
                }
            }
        }
        out.push_str(rest);
        out
    }

    /// The placeholder names of the template, in order.
    pub fn placeholders(&self) -> Vec<&'static str> {
        let mut names = Vec::new();
        let mut rest = self.template;
        while let Some(open) = rest.find('{') {
            let after = &rest[open + 1..];
            let Some(close) = after.find('}') else {
                break;
            };
            names.push(&after[..close]);
            rest = &after[close + 1..];
        }
        names
    }
}

macro_rules! scenario_file {
    ($name:literal) => {
        (
            $name,
            include_str!(concat!("../../assets/scenarios/", $name)),
        )
    };
}

const fn lesson(
    title: &'static str,
    file: (&'static str, &'static str),
    equation: &'static str,
    template: &'static str,
    figures: &'static [Figure],
) -> Lesson {
    Lesson {
        title,
        file: file.0,
        toml: file.1,
        equation,
        template,
        figures,
    }
}

const fn fig(name: &'static str, shown: &'static str) -> Figure {
    Figure::new(name, shown)
}

/// On the period plot: component `component` (0 E, 1 N, 2 U) over period `period`.
const fn period(component: usize, period: usize) -> Mark {
    Mark::Period { component, period }
}

/// On the angle plot: `∫ε^n dt` of component `component` at `t_h` hours.
const fn acc(component: usize, t_h: f64) -> Mark {
    Mark::Accumulated { component, t_h }
}

/// On the position plot at `t_h` hours, in `unit`.
const fn pos(t_h: f64, unit: Length) -> Mark {
    Mark::Position { t_h, unit }
}

/// Read in the Error budget: its rms position error at the end of a 24 h run, in `case`.
const fn budget(case: &'static str, unit: &'static str) -> Quote {
    Quote {
        source: "Error budget: rms position error after 24 h",
        case,
        unit,
    }
}

const E: usize = 0;
const N: usize = 1;
const U: usize = 2;

/// The index in [`LESSONS`] of the lesson with id `id`.
pub fn index_of(id: &str) -> Option<usize> {
    LESSONS.iter().position(|l| l.id() == id)
}

/// The lessons: first the auto-compensation the paper builds on (its introduction), then the
/// paper's sections in order, then the moving vehicle.
pub const LESSONS: [Lesson; 17] = [
    lesson(
        "A. Auto-compensation (1/2): a static IMU",
        scenario_file!("intro_1_auto_compensation_static.toml"),
        "ε^n = C_b^n b_g, constant: ∫ε^n dt = b t",
        "A constant gyro bias of 0.01°/h on each body axis, the IMU not turning (body x, y, z \
         along E, N, U). Nothing modulates the drift: after 24 h ∫ε^n dt is {acc_24h_arcsec}\" on every \
         axis, and the longitude error grows at ε_N cos L + ε_U sin L, beside the 84-minute \
         Schuler and 24-hour swings: the position error reaches about {pos_24h_km} km ({pos_24h_nmi} nmi). \
         The next lesson turns the same IMU.",
        &[
            fig("acc_24h_arcsec", "864").at(acc(U, 24.0)),
            fig("pos_24h_km", "31.7").at(pos(24.0, Length::Km)),
            fig("pos_24h_nmi", "17.1"),
        ],
    ),
    lesson(
        "A. Auto-compensation (2/2): turning about U",
        scenario_file!("intro_1_auto_compensation.toml"),
        "∫₀^T C_b^n b_g dt = [0, 0, (M b_g)_U T]",
        "The same bias, the IMU turning about U at 6°/s. The horizontal part of the bias turns \
         with the IMU: over each 60 s turn it cancels (the E and N period bars are zero), while \
         the part along the rotation axis adds b_z T = {per_turn_u_arcsec}\" every turn ({acc_24h_u_arcsec}\" after 24 h, as \
         before). The 24 h position error drops from {still_pos_24h_km} km to about {pos_24h_km} km ({pos_24h_nmi} nmi): what \
         is left is the vertical bias, which rotation about U cannot touch.",
        &[
            fig("per_turn_u_arcsec", "0.6").at(period(U, 1)),
            fig("acc_24h_u_arcsec", "864").at(acc(U, 24.0)),
            fig("still_pos_24h_km", "31.7"),
            fig("pos_24h_km", "11.5").at(pos(24.0, Length::Km)),
            fig("pos_24h_nmi", "6.2"),
        ],
    ),
    lesson(
        "B. What rotation cannot cancel",
        scenario_file!("intro_2_rotation_axis_bias.toml"),
        "∫₀^T ε_U dt = b_z cos θ · T",
        "Only a 0.01°/h bias on body z, the rotation axis: each turn adds {per_turn_u_arcsec}\" about U, exactly \
         as if the IMU stood still, and the position error reaches about {pos_24h_km} km in 24 h. \
         Tilt the IMU by θ = {tilt_deg}° (IMU attitude) and only b_z cos θ = {tilted_per_turn_u_arcsec}\" per turn stays along \
         U. Choose the dual-axis-16 scheme and body z is turned over: the period bars and the \
         24 h accumulation drop to zero and the position error to about {dual_pos_24h_m} m.",
        &[
            fig("per_turn_u_arcsec", "0.6").at(period(U, 1)),
            fig("pos_24h_km", "11.5").at(pos(24.0, Length::Km)),
            fig("tilt_deg", "30"),
            fig("tilted_per_turn_u_arcsec", "0.52"),
            fig("dual_pos_24h_m", "0.2"),
        ],
    ),
    lesson(
        "C. Scale factor × rotation rate",
        scenario_file!("intro_3_scale_factor.toml"),
        "∫₀^T ε_U dt = δK_z (2π sign(ω) + ω_ieU T)   (eq. 17 with Δ' = M(δK + ΔC)M^T)",
        "A 10 ppm scale-factor error on the z gyro, turning one way at 6°/s. The z gyro measures \
         the turn itself, 360° a turn, 10 ppm too much: 2π × 10 ppm = {per_turn_arcsec}\" each turn, a \
         drift of {drift_deg_h}°/h, about 22 times the bias of lesson A. After 24 h ∫ε_U dt is about {acc_24h_u_arcsec}\" \
         ({acc_24h_u_deg}°), and through the longitude error (ε_U sin L) the position error reaches about \
         {pos_24h_km} km. Choose reversing: the ±2π terms cancel, {rev_per_period_u_arcsec}\" per 120 s period remains and \
         the position error drops: it peaks at about {rev_peak_m} m, {rev_peak_h} h in, and is \
         about {rev_pos_24h_m} m at 24 h.",
        &[
            fig("per_turn_arcsec", "12.96").at(period(U, 1)),
            fig("drift_deg_h", "0.216"),
            fig("acc_24h_u_arcsec", "18669").at(acc(U, 24.0)),
            fig("acc_24h_u_deg", "5.2"),
            fig("pos_24h_km", "249").at(pos(24.0, Length::Km)),
            fig("rev_per_period_u_arcsec", "0.009"),
            fig("rev_peak_m", "251"),
            fig("rev_peak_h", "8.1"),
            fig("rev_pos_24h_m", "88"),
        ],
    ),
    lesson(
        "D. Asymmetry survives reversing",
        scenario_file!("intro_4_asymmetry.toml"),
        "δKa_z |ω_z|: the same sign for +ω and −ω",
        "A 10 ppm scale-factor asymmetry on the z gyro (the scale factor is 1 + δKa for \
         positive and 1 − δKa for negative rates), turning forward and back at 6°/s. The \
         error δKa·|ω| does not change sign with the direction, so each 120 s period adds \
         2 × {per_turn_arcsec}\" = {per_period_u_arcsec}\", as much as one-way rotation would: after 24 h ∫ε_U dt is \
         about {acc_24h_u_arcsec}\" and the position error about {pos_24h_km} km. No closed form is shown (the \
         readout says “eq. (17): no closed form with asymmetry”): |ω| has kinks where a body \
         rate changes sign.",
        &[
            fig("per_turn_arcsec", "12.96"),
            fig("per_period_u_arcsec", "25.92").at(period(U, 1)),
            fig("acc_24h_u_arcsec", "18662").at(acc(U, 24.0)),
            fig("pos_24h_km", "249").at(pos(24.0, Length::Km)),
        ],
    ),
    lesson(
        "3.1 One direction: the rate term",
        scenario_file!("sec3_1_one_direction.toml"),
        "∫₀^T ε_U dt = Δ'33 (2π sign(ω) + ω_ieU T)   (eq. 17)",
        "Δ'33 = 1e-6 rad (η_zx = 0.4125\" with the IMU tilted 45° about body x), turning one way \
         at 6°/s. Every 60 s turn adds 2π·1e-6 rad = {per_turn_u_arcsec}\" about U, the same sign each time: \
         after 24 h ({turns_24h} turns) the accumulated angle ∫ε_U dt reaches about {acc_24h_u_arcsec}\" = {acc_24h_u_deg}° \
         (the paper's 0.5°, 30'). The period plot shows a constant U bar on the dashed eq. (17) \
         line; the dashed U curve of the angle plot climbs straight.",
        &[
            fig("per_turn_u_arcsec", "1.296").at(period(U, 1)),
            fig("turns_24h", "1440"),
            fig("acc_24h_u_arcsec", "1866").at(acc(U, 24.0)),
            fig("acc_24h_u_deg", "0.518"),
        ],
    ),
    lesson(
        "3.1 Forward/reverse removes it",
        scenario_file!("sec3_1_forward_reverse.toml"),
        "sign(ω) alternates: 2π·Δ'33 − 2π·Δ'33 = 0",
        "The same IMU turned +360° then −360°. The 2π sign(ω) Δ'33 term cancels over each \
         120 s period: the U bar drops from {one_way_per_turn_u_arcsec}\" per turn to {per_period_u_arcsec}\" per period (the \
         Earth-rate term Δ'33 ω_ieU T), and after 24 h ∫ε_U dt is about {acc_24h_u_arcsec}\" instead of \
         {one_way_acc_24h_u_arcsec}\" ({one_way_acc_24h_u_deg}°). Only the small Earth-rate terms of eq. (17) remain.",
        &[
            fig("one_way_per_turn_u_arcsec", "1.296"),
            fig("per_period_u_arcsec", "0.0009").at(period(U, 1)),
            fig("acc_24h_u_arcsec", "0.65").at(acc(U, 24.0)),
            fig("one_way_acc_24h_u_arcsec", "1867"),
            fig("one_way_acc_24h_u_deg", "0.518"),
        ],
    ),
    lesson(
        "3.2 Aligned axis: only η_xz, η_yz survive",
        scenario_file!("sec3_2_aligned_axis.toml"),
        "∫₀^T ε dt ≈ [−(η_xz + η_yz) ω_ieN T/2, 0, 0]   (eq. 20)",
        "All six η = 10\", body z along the rotation axis (M = Rz(θ0), θ0 = 30°), \
         forward/reverse at 6°/s. Each 60 s turn leaves only East: −(10\" + 10\")·ω_ieN·T/2 \
         = {eq20_per_turn_e_arcsec}\" (ω_ieN = {w_ie_n_deg_h}°/h at 30°), so each 120 s period gives {per_period_e_arcsec}\" East \
         while N and U are zero. After 24 h ∫ε_E dt is about {acc_24h_e_arcsec}\"; η_xy, η_zy, η_yx and \
         η_zx do nothing.",
        &[
            fig("eq20_per_turn_e_arcsec", "−0.0379"),
            fig("w_ie_n_deg_h", "13.0"),
            fig("per_period_e_arcsec", "−0.0758").at(period(E, 1)),
            fig("acc_24h_e_arcsec", "−54.6").at(acc(E, 24.0)),
        ],
    ),
    lesson(
        "3.2 Tilted axis: the eq. (21) residue",
        scenario_file!("sec3_2_tilted_axis.toml"),
        "ω_e·sin θ·sin Δθ ≈ 15°/h × sin 1° × sin 2\" ≈ 2.5e-6 °/h   (eq. 22)",
        "Body z tilted 1° from the rotation axis, all η = 2\". Eq. (20) alone predicts \
         {eq20_per_period_e_arcsec}\" East per 120 s period; the period plot shows {per_period_e_arcsec}\". The difference, \
         {residue_per_period_arcsec}\" per period or about {residue_deg_h} °/h, is the eq. (21) residue of order \
         sin θ·sin Δθ, as eq. (22)'s 2.5e-6 °/h says: negligible. N and U stay at zero and \
         after 24 h ∫ε_E dt is about {acc_24h_e_arcsec}\".",
        &[
            fig("eq20_per_period_e_arcsec", "−0.01516"),
            fig("per_period_e_arcsec", "−0.01542").at(period(E, 1)),
            fig("residue_per_period_arcsec", "2.6e-4"),
            fig("residue_deg_h", "2.2e-6"),
            fig("acc_24h_e_arcsec", "−11.1").at(acc(E, 24.0)),
        ],
    ),
    lesson(
        "3.3 Orthogonal mounting, dual axis",
        scenario_file!("sec3_3_orthogonal_dual_axis.toml"),
        "η_yz = η_xz, η_xy = η_zy, η_zx = η_yx  =>  ∫₀^T ε dt = [(Δ'12 − Δ'21) ω_ieN T/2, 0, 0]   (eq. 23-25)",
        "An orthogonal (antisymmetric) mounting error of 10-20\" with the IMU tilted 10° off \
         the axes, under the dual-axis sixteen-position scheme (9°/s, 60 s stops, T = {period_s} s). \
         The halves flip the sign of the one surviving term of eq. (24): the period bars are \
         at the rounding level ({rounding_arcsec}\") and ∫ε^n dt comes back to zero at the end of every \
         period, though it swings by up to about {swing_arcsec}\" within one. Compare the next lesson.",
        &[
            fig("period_s", "1280"),
            fig("rounding_arcsec", "1e-14"),
            fig("swing_arcsec", "54"),
        ],
    ),
    lesson(
        "3.3 Skew mounting, dual axis",
        scenario_file!("sec3_3_skew_dual_axis.toml"),
        "ΔC = ½(ΔC − ΔC^T) + ½(ΔC + ΔC^T)   (eq. 26): only the first part cancels",
        "The same angles with the signs that make the error symmetric (skew: axes not \
         orthogonal), same attitude and scheme. No rotation relative to the local level frame \
         cancels it: every {period_s} s period leaves {per_period_n_arcsec}\" North and {per_period_u_arcsec}\" Up, East cancels. \
         At the end of the last whole period ({whole_periods} periods, {whole_h} h) ∫ε^n dt is about \
         [{whole_e_arcsec}, {whole_n_arcsec}, {whole_u_arcsec}]\". The {end_h} h value, [{end_e_arcsec}, {end_n_arcsec}, {end_u_arcsec}]\", falls {into_s} s into the \
         {next_period}rd period: its East part is the swing inside that unfinished period, not an \
         accumulation. The position error reaches about {pos_end_km} km ({ortho_pos_end_km} km in the orthogonal \
         case). Calibrate skew errors carefully (conclusion 3).",
        &[
            fig("period_s", "1280"),
            fig("per_period_n_arcsec", "−0.64").at(period(N, 1)),
            fig("per_period_u_arcsec", "−0.02"),
            fig("whole_periods", "202"),
            fig("whole_h", "71.8"),
            fig("whole_e_arcsec", "0"),
            fig("whole_n_arcsec", "−128.4"),
            fig("whole_u_arcsec", "−4.6"),
            fig("end_h", "72"),
            fig("end_e_arcsec", "−120").at(acc(E, 72.0)),
            fig("end_n_arcsec", "−129").at(acc(N, 72.0)),
            fig("end_u_arcsec", "−4.6"),
            fig("into_s", "640"),
            fig("next_period", "203"),
            fig("pos_end_km", "5.7").at(pos(72.0, Length::Km)),
            fig("ortho_pos_end_km", "0.86"),
        ],
    ),
    lesson(
        "Conclusion (4): four-position rotate-stop",
        scenario_file!("sec4_four_position.toml"),
        "WSN-7B positions 0, 180, 270, 90, 0 with stops: 270° forward, 270° back",
        "The IMU of sec. 3.1 (Δ'33 = 1e-6 rad) on the four-position rotate-stop scheme at \
         10°/s with 300 s stops (T = {period_s} s). Each turn is undone within the period, so the \
         2π sign(ω) term never accumulates: the U bar is {per_period_u_arcsec}\" per period, ∫ε_U dt is about \
         {whole_u_arcsec}\" after the last whole period ({whole_periods} periods, {whole_h} h) and {acc_24h_u_arcsec}\" at 24 h, inside \
         the {next_period}th, against {one_way_acc_24h_u_arcsec}\" ({one_way_acc_24h_u_deg}°) for the one-way turn.",
        &[
            fig("period_s", "1254"),
            fig("per_period_u_arcsec", "0.009").at(period(U, 1)),
            fig("whole_u_arcsec", "0.63"),
            fig("whole_periods", "68"),
            fig("whole_h", "23.7"),
            fig("acc_24h_u_arcsec", "0.96").at(acc(U, 24.0)),
            fig("next_period", "69"),
            fig("one_way_acc_24h_u_arcsec", "1867"),
            fig("one_way_acc_24h_u_deg", "0.518"),
        ],
    ),
    lesson(
        "Dual axis in the wrong order",
        scenario_file!("dual_axis_bad_order.toml"),
        "outer +180, inner +180, repeated: sign(ω) never changes on either axis",
        "The skew IMU of sec. 3.3 on a dual-axis sequence whose gimbals always turn the same \
         way (outer +180°, inner +180°, {period_s} s period). It is back at its start only every two \
         periods ({cycle_s} s): period 1 adds about [{p1_e_arcsec}, {p1_n_arcsec}, {p1_u_arcsec}]\" and period 2 \
         [{p2_e_arcsec}, {p2_n_arcsec}, {p2_u_arcsec}]\", so E and U alternate and nearly cancel over the cycle while N \
         adds about {cycle_n_arcsec}\" per cycle. The period plot draws the odd and the even periods \
         as bars of their own (E and U on either side of zero), the readout lists period 1, \
         period 2 and the cycle. Conclusion (4)'s rule is broken \
         on both axes: after {end_h} h ({cycles} cycles) ∫ε_N dt is about {end_n_arcsec}\" ({end_n_deg}°) against \
         {dual16_n_arcsec}\" for the sixteen-position sequence with the same IMU.",
        &[
            fig("period_s", "160"),
            fig("cycle_s", "320"),
            fig("p1_e_arcsec", "−2.6"),
            fig("p1_n_arcsec", "−55.8").at(period(N, 1)),
            fig("p1_u_arcsec", "−31.2").at(period(U, 1)),
            fig("p2_e_arcsec", "+2.6"),
            fig("p2_n_arcsec", "−55.9"),
            fig("p2_u_arcsec", "+31.9"),
            fig("cycle_n_arcsec", "−111.7"),
            fig("end_h", "72"),
            fig("cycles", "810"),
            fig("end_n_arcsec", "−90 459").at(acc(N, 72.0)),
            fig("end_n_deg", "−25"),
            fig("dual16_n_arcsec", "−128"),
        ],
    ),
lesson(
        "V. The ship turns (1/2): no isolation",
        scenario_file!("vehicle_1_ship_turns.toml"),
        "∫ε_U dt = δK_z·(2π·turns of the IMU about U + ω_ieU·t)",
        "Lesson C's IMU (δK_z = 10 ppm) reversing at 6°/s on a ship that changes course by +90° \
         (at 3°/s) every 3 h: eight turns, two full circles in 24 h. Reversing cancels the \
         scheme's own turns, but the ship's turn the IMU about U as well and nothing turns them \
         back: each 90° turn adds δK_z·π/2 = {per_turn_arcsec}\" about U (a spike of {period_with_turn_arcsec}\" in the period \
         plot, at 2 h, 5 h, ...), each full circle 2π·δK_z = {per_circle_arcsec}\". After 24 h ∫ε_U dt is \
         {acc_24h_u_arcsec}\" and the position error {pos_24h_m} m. The next lesson isolates the heading.",
        &[
            fig("per_turn_arcsec", "3.24"),
            fig("period_with_turn_arcsec", "3.25"),
            fig("per_circle_arcsec", "12.96"),
            fig("acc_24h_u_arcsec", "32.42").at(acc(U, 24.0)),
            fig("pos_24h_m", "426").at(pos(24.0, Length::M)),
        ],
    ),
    lesson(
        "V. The ship turns (2/2): heading isolated",
        scenario_file!("vehicle_1_ship_turns_isolated.toml"),
        "α → α − (ψ(t) − ψ0): the outer gimbal takes out the ship's yaw",
        "The same ship and turns with heading isolation: the outer gimbal turns by minus the \
         ship's change of yaw, so in n the IMU turns by the reversing scheme alone, as on a ship \
         at rest. What is left after 24 h is the scale factor's Earth-rate part, \
         δK_z·ω_ieU·t = {earth_rate_part_arcsec}\": ∫ε_U dt = {acc_24h_u_arcsec}\", {removed_arcsec}\" less than without \
         isolation (the two circles), and the position error {pos_24h_m} m instead of {pos_unisolated_m} m. \
         This is why marine systems isolate the heading.",
        &[
            fig("earth_rate_part_arcsec", "6.50"),
            fig("acc_24h_u_arcsec", "6.50").at(acc(U, 24.0)),
            fig("removed_arcsec", "25.92"),
            fig("pos_24h_m", "87.6").at(pos(24.0, Length::M)),
            fig("pos_unisolated_m", "426"),
        ],
    ),
    lesson(
        "V. Roll and pitch: the outer axis swings",
        scenario_file!("vehicle_2_roll_and_pitch.toml"),
        "C_b^n = C_v^n·Rz(α)·Rx(β)·M,   C_v^n = Rz(ψ)·Rx(θ)·Ry(γ)",
        "Sec. 3.2's aligned axis (all η = 10\", reversing at 6°/s) on a ship rolling 10° (8 s) and \
         pitching 4° (6 s): the deck swings the outer axis, and the gyros sense the sway's rates \
         through ΔC. Yet what survives a 120 s period is still eq. (20)'s East term, a little \
         smaller: {per_period_e_arcsec}\" against {at_rest_per_period_e_arcsec}\" at rest (the swinging axis sees \
         less of ω_ieN), while N and U stay zero. After 24 h ∫ε_E dt is {acc_24h_e_arcsec}\" against \
         {at_rest_acc_24h_e_arcsec}\" at rest: roll and pitch do not spoil the cancellation of sec. 3.2; \
         the ship's turns do (lessons V 1/2).",
        &[
            fig("per_period_e_arcsec", "−0.0751").at(period(E, 1)),
            fig("at_rest_per_period_e_arcsec", "−0.0758"),
            fig("acc_24h_e_arcsec", "−54.07").at(acc(E, 24.0)),
            fig("at_rest_acc_24h_e_arcsec", "−54.56"),
        ],
    ),
    lesson(
        "N. Noise: what no rotation cancels",
        scenario_file!("noise_1_what_rotation_cannot_cancel.toml"),
        "P' = F P + P F^T + G(t) Q G(t)^T,   C Q C^T = Q for white noise alike on every axis",
        "Open the Error budget tab: this IMU has no constant error, only a gyro bias \
         instability of 0.005°/h on each axis, a Gauss-Markov bias that wanders slowly \
         (τ = 10 h, far longer than dual-axis-16's 800 s period). Rotation modulates it like a \
         constant bias: after 24 h the rms position error is {rot_long_m} m turning against \
         {static_long_km} km static. With τ = 10 s, shorter than a step, the bias is white noise of \
         PSD 2s²τ and rotation barely helps: {rot_short_m} m against {static_short_m} m static. An angle random \
         walk of 0.002°/sqrt(h) is white noise alike on every axis, which no turn changes \
         (C Q C^T = Q): {arw_m} m static and turning. The budget marks such terms (noise): no \
         calibration removes them, only a better sensor.",
        &[
            fig("rot_long_m", "21").quoted(budget("tau = 10 h, turning", "m")),
            fig("static_long_km", "10.0").quoted(budget("tau = 10 h, static", "km")),
            fig("rot_short_m", "307").quoted(budget("tau = 10 s, turning", "m")),
            fig("static_short_m", "353").quoted(budget("tau = 10 s, static", "m")),
            fig("arw_m", "1896").quoted(budget("ARW alone, either", "m")),
        ],
    ),
];
