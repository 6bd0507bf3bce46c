//! Lessons that walk through the paper: each a scenario from `assets/scenarios/` (embedded, so
//! the web build has them) and a short text with its equation and the number the screen shows.
//! The numbers are the engine's (`rins-explorer simulate FILE --json`); `tests/gui/lessons.rs`
//! checks them.

use crate::scenario::{Scenario, ScenarioError};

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
    /// What to look at, with the numbers the screen shows.
    pub text: &'static str,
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
    text: &'static str,
) -> Lesson {
    Lesson {
        title,
        file: file.0,
        toml: file.1,
        equation,
        text,
    }
}

/// The index in [`LESSONS`] of the lesson with id `id`.
pub fn index_of(id: &str) -> Option<usize> {
    LESSONS.iter().position(|l| l.id() == id)
}

/// The lessons: first the auto-compensation the paper builds on (its introduction), then the
/// paper's sections in order.
pub const LESSONS: [Lesson; 13] = [
    lesson(
        "A. Auto-compensation (1/2): a static IMU",
        scenario_file!("intro_1_auto_compensation_static.toml"),
        "ε^n = C_b^n b_g, constant: ∫ε^n dt = b t",
        "A constant gyro bias of 0.01°/h on each body axis, the IMU not turning (body x, y, z \
         along E, N, U). Nothing modulates the drift: after 24 h ∫ε^n dt is 864\" on every \
         axis, and the longitude error grows at ε_N cos L + ε_U sin L, beside the 84-minute \
         Schuler and 24-hour swings: the position error reaches about 31.7 km (17.1 nmi). \
         The next lesson turns the same IMU.",
    ),
    lesson(
        "A. Auto-compensation (2/2): turning about U",
        scenario_file!("intro_1_auto_compensation.toml"),
        "∫₀^T C_b^n b_g dt = [0, 0, (M b_g)_U T]",
        "The same bias, the IMU turning about U at 6°/s. The horizontal part of the bias turns \
         with the IMU: over each 60 s turn it cancels (the E and N period bars are zero), while \
         the part along the rotation axis adds b_z T = 0.6\" every turn (864\" after 24 h, as \
         before). The 24 h position error drops from 31.7 km to about 11.5 km (6.2 nmi): what \
         is left is the vertical bias, which rotation about U cannot touch.",
    ),
    lesson(
        "B. What rotation cannot cancel",
        scenario_file!("intro_2_rotation_axis_bias.toml"),
        "∫₀^T ε_U dt = b_z cos θ · T",
        "Only a 0.01°/h bias on body z, the rotation axis: each turn adds 0.6\" about U, exactly \
         as if the IMU stood still, and the position error reaches about 11.5 km in 24 h. \
         Tilt the IMU by θ = 30° (IMU attitude) and only b_z cos θ = 0.52\" per turn stays along \
         U. Choose the dual-axis-16 scheme and body z is turned over: the period bars and the \
         24 h accumulation drop to zero and the position error to about 0.2 m.",
    ),
    lesson(
        "C. Scale factor × rotation rate",
        scenario_file!("intro_3_scale_factor.toml"),
        "∫₀^T ε_U dt = δK_z (2π sign(ω) + ω_ieU T)   (eq. 17 with Δ' = M(δK + ΔC)M^T)",
        "A 10 ppm scale-factor error on the z gyro, turning one way at 6°/s. The z gyro measures \
         the turn itself, 360° a turn, 10 ppm too much: 2π × 10 ppm = 12.96\" each turn, a \
         drift of 0.216°/h, 20 times the bias of lesson A. After 24 h ∫ε_U dt is about 18669\" \
         (5.2°), and through the longitude error (ε_U sin L) the position error reaches about \
         249 km. Choose reversing: the ±2π terms cancel, 0.009\" per 120 s period remains and \
         the position error drops to about 88 m.",
    ),
    lesson(
        "D. Asymmetry survives reversing",
        scenario_file!("intro_4_asymmetry.toml"),
        "δKa_z |ω_z|: the same sign for +ω and −ω",
        "A 10 ppm scale-factor asymmetry on the z gyro (the scale factor is 1 + δKa for \
         positive and 1 − δKa for negative rates), turning forward and back at 6°/s. The \
         error δKa·|ω| does not change sign with the direction, so each 120 s period adds \
         2 × 12.96\" = 25.92\", as much as one-way rotation would: after 24 h ∫ε_U dt is \
         about 18662\" and the position error about 249 km. No closed form is shown (the \
         readout says so): |ω| has kinks where a body rate changes sign.",
    ),
    lesson(
        "3.1 One direction: the rate term",
        scenario_file!("sec3_1_one_direction.toml"),
        "∫₀^T ε_U dt = Δ'33 (2π sign(ω) + ω_ieU T)   (eq. 17)",
        "Δ'33 = 1e-6 rad (η_zx = 0.4125\" with the IMU tilted 45° about body x), turning one way \
         at 6°/s. Every 60 s turn adds 2π·1e-6 rad = 1.296\" about U, the same sign each time: \
         after 24 h (1440 turns) the accumulated angle ∫ε_U dt reaches about 1866\" = 0.518° \
         (the paper's 0.5°, 30'). The period plot shows a constant U bar on the dashed eq. (17) \
         line; the dashed U curve of the angle plot climbs straight.",
    ),
    lesson(
        "3.1 Forward/reverse removes it",
        scenario_file!("sec3_1_forward_reverse.toml"),
        "sign(ω) alternates: 2π·Δ'33 − 2π·Δ'33 = 0",
        "The same IMU turned +360° then −360°. The 2π sign(ω) Δ'33 term cancels over each \
         120 s period: the U bar drops from 1.296\" per turn to 0.0009\" per period (the \
         Earth-rate term Δ'33 ω_ieU T), and after 24 h ∫ε_U dt is about 0.65\" instead of \
         1867\" (0.518°). Only the small Earth-rate terms of eq. (17) remain.",
    ),
    lesson(
        "3.2 Aligned axis: only η_xz, η_yz survive",
        scenario_file!("sec3_2_aligned_axis.toml"),
        "∫₀^T ε dt ≈ [−(η_xz + η_yz) ω_ieN T/2, 0, 0]   (eq. 20)",
        "All six η = 10\", body z along the rotation axis (M = Rz(θ0), θ0 = 30°), \
         forward/reverse at 6°/s. Each 60 s turn leaves only East: −(10\" + 10\")·ω_ieN·T/2 \
         = −0.0379\" (ω_ieN = 13.0°/h at 30°), so each 120 s period gives −0.0758\" East \
         while N and U are zero. After 24 h ∫ε_E dt is about −54.6\"; η_xy, η_zy, η_yx and \
         η_zx do nothing.",
    ),
    lesson(
        "3.2 Tilted axis: the eq. (21) residue",
        scenario_file!("sec3_2_tilted_axis.toml"),
        "ω_e·sin θ·sin Δθ ≈ 15°/h × sin 1° × sin 2\" ≈ 2.5e-6 °/h   (eq. 22)",
        "Body z tilted 1° from the rotation axis, all η = 2\". Eq. (20) alone predicts \
         −0.01516\" East per 120 s period; the period plot shows −0.01542\". The difference, \
         2.6e-4\" per period or about 2.2e-6 °/h, is the eq. (21) residue of order \
         sin θ·sin Δθ, as eq. (22)'s 2.5e-6 °/h says: negligible. N and U stay at zero and \
         after 24 h ∫ε_E dt is about −11.1\".",
    ),
    lesson(
        "3.3 Orthogonal mounting, dual axis",
        scenario_file!("sec3_3_orthogonal_dual_axis.toml"),
        "η_yz = η_xz, η_xy = η_zy, η_zx = η_yx  =>  ∫₀^T ε dt = [(Δ'12 − Δ'21) ω_ieN T/2, 0, 0]   (eq. 23-25)",
        "An orthogonal (antisymmetric) mounting error of 10-20\" with the IMU tilted 10° off \
         the axes, under the dual-axis sixteen-position scheme (9°/s, 60 s stops, T = 1280 s). \
         The halves flip the sign of the one surviving term of eq. (24): the period bars are \
         at the rounding level (1e-14\") and ∫ε^n dt comes back to zero at the end of every \
         period, though it swings by up to about 54\" within one. Compare the next lesson.",
    ),
    lesson(
        "3.3 Skew mounting, dual axis",
        scenario_file!("sec3_3_skew_dual_axis.toml"),
        "ΔC = ½(ΔC − ΔC^T) + ½(ΔC + ΔC^T)   (eq. 26): only the first part cancels",
        "The same angles with the signs that make the error symmetric (skew: axes not \
         orthogonal), same attitude and scheme. No rotation relative to the local level frame \
         cancels it: every 1280 s period leaves −0.64\" North and −0.02\" Up, East cancels. \
         At the end of the last whole period (202 periods, 71.8 h) ∫ε^n dt is about \
         [0, −128.4, −4.6]\". The 72 h value, [−120, −129, −4.6]\", falls 640 s into the \
         203rd period: its East part is the swing inside that unfinished period, not an \
         accumulation. The position error reaches about 5.7 km (0.86 km in the orthogonal \
         case). Calibrate skew errors carefully (conclusion 3).",
    ),
    lesson(
        "Conclusion (4): four-position rotate-stop",
        scenario_file!("sec4_four_position.toml"),
        "WSN-7B positions 0, 180, 270, 90, 0 with stops: 270° forward, 270° back",
        "The IMU of sec. 3.1 (Δ'33 = 1e-6 rad) on the four-position rotate-stop scheme at \
         10°/s with 300 s stops (T = 1254 s). Each turn is undone within the period, so the \
         2π sign(ω) term never accumulates: the U bar is 0.009\" per period, ∫ε_U dt is about \
         0.63\" after the last whole period (68 periods, 23.7 h) and 0.96\" at 24 h, inside \
         the 69th, against 1867\" (0.518°) for the one-way turn.",
    ),
    lesson(
        "Dual axis in the wrong order",
        scenario_file!("dual_axis_bad_order.toml"),
        "outer +180, inner +180, repeated: sign(ω) never changes on either axis",
        "The skew IMU of sec. 3.3 on a dual-axis sequence whose gimbals always turn the same \
         way (outer +180°, inner +180°, 160 s period). It is back at its start only every two \
         periods (320 s): period 1 adds about [−2.6, −55.8, −31.2]\" and period 2 \
         [+2.6, −55.9, +31.9]\", so E and U alternate and nearly cancel over the cycle while N \
         adds about −111.7\" per cycle. The period plot draws both periods (E and U zigzag), \
         the readout lists period 1, period 2 and the cycle. Conclusion (4)'s rule is broken \
         on both axes: after 72 h (810 cycles) ∫ε_N dt is about −90 460\" (−25°) against \
         −128\" for the sixteen-position sequence with the same IMU.",
    ),
];
