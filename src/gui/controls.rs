//! The side panel: every scenario value, named by its symbol in the paper, with tooltips.
//!
//! A change is tried on a copy of the scenario and kept only if [`Scenario::validate`] accepts
//! it; otherwise the field keeps its old value and shows the validator's message in red.

use crate::engine::earth::EarthModel;
use crate::engine::mounting::{split_orthogonal_skew, ARCSEC_PER_RAD};
use crate::engine::scheme::{GimbalAxis, Step};
use crate::scenario::{Scenario, SchemePreset, StepSpec, MAX_DWELL_S};
use eframe::egui;
use std::collections::BTreeMap;

/// Refused edits: the key's dotted path and the validator's message.
pub type FieldErrors = BTreeMap<String, String>;

/// State of the controls that is not part of the scenario.
#[derive(Default)]
pub struct ControlsState {
    /// Refused edits, shown next to their fields.
    pub errors: FieldErrors,
    /// The custom steps kept while another preset is chosen (a preset must have no steps).
    pub stashed_steps: Vec<StepSpec>,
}

/// Tries `edit` on a copy of `scenario`; keeps it if valid. Returns whether it changed.
fn try_edit(
    scenario: &mut Scenario,
    errors: &mut FieldErrors,
    key: &str,
    edit: impl FnOnce(&mut Scenario),
) -> bool {
    let mut candidate = scenario.clone();
    edit(&mut candidate);
    if candidate == *scenario {
        return false;
    }
    match candidate.validate() {
        Ok(()) => {
            *scenario = candidate;
            errors.remove(key);
            true
        }
        Err(e) => {
            errors.insert(key.to_owned(), e.to_string());
            false
        }
    }
}

/// One numeric row: the symbol (with tooltip), the value, the unit; the error below it.
#[allow(clippy::too_many_arguments)]
fn number_row(
    ui: &mut egui::Ui,
    scenario: &mut Scenario,
    errors: &mut FieldErrors,
    key: &str,
    symbol: &str,
    tooltip: &str,
    unit: &str,
    speed: f64,
    get: impl Fn(&Scenario) -> f64,
    set: impl FnOnce(&mut Scenario, f64),
) -> bool {
    let mut value = get(scenario);
    let mut changed = false;
    let label = ui.label(symbol).on_hover_text(tooltip);
    let response = ui
        .add(
            egui::DragValue::new(&mut value)
                .speed(speed)
                .max_decimals(6)
                .suffix(format!(" {unit}")),
        )
        .labelled_by(label.id)
        .on_hover_text(tooltip);
    if response.changed() {
        changed = try_edit(scenario, errors, key, |s| set(s, value));
    }
    ui.end_row();
    if let Some(message) = errors.get(key) {
        ui.label("");
        ui.colored_label(ui.visuals().error_fg_color, format!("refused: {message}"));
        ui.end_row();
    }
    changed
}

const GYRO_KEYS: [(&str, &str); 6] = [
    ("xy", "gyro on body x tilted toward body y"),
    ("xz", "gyro on body x tilted toward body z"),
    ("yx", "gyro on body y tilted toward body x"),
    ("yz", "gyro on body y tilted toward body z"),
    ("zx", "gyro on body z tilted toward body x"),
    ("zy", "gyro on body z tilted toward body y"),
];

fn mounting_get(m: &crate::scenario::MountingArcsec, k: &str) -> f64 {
    match k {
        "xy" => m.xy,
        "xz" => m.xz,
        "yx" => m.yx,
        "yz" => m.yz,
        "zx" => m.zx,
        _ => m.zy,
    }
}

fn mounting_set(m: &mut crate::scenario::MountingArcsec, k: &str, v: f64) {
    match k {
        "xy" => m.xy = v,
        "xz" => m.xz = v,
        "yx" => m.yx = v,
        "yz" => m.yz = v,
        "zx" => m.zx = v,
        _ => m.zy = v,
    }
}

/// Draws the controls; returns whether the scenario changed.
pub fn controls_ui(ui: &mut egui::Ui, scenario: &mut Scenario, state: &mut ControlsState) -> bool {
    let mut changed = false;
    let errors = &mut state.errors;

    ui.horizontal(|ui| {
        let label = ui
            .label("name")
            .on_hover_text("Free text, saved in the scenario file.");
        let mut name = scenario.name.clone();
        if ui
            .add(egui::TextEdit::singleline(&mut name).desired_width(220.0))
            .labelled_by(label.id)
            .changed()
        {
            scenario.name = name;
            changed = true;
        }
    });

    egui::CollapsingHeader::new("Gyro mounting errors  η_ij (eq. 8)")
        .default_open(true)
        .show(ui, |ui| {
            egui::Grid::new("gyro_grid")
                .num_columns(2)
                .spacing([12.0, 3.0])
                .show(ui, |ui| {
                    for (k, what) in GYRO_KEYS {
                        let key = format!("gyro_mounting_arcsec.{k}");
                        let tip = format!(
                            "η_{k}: {what}, arcsec (within ±3600). Row {} of ΔC in eq. (8); \
                         the rate error is ΔC·ω_ib^b (eq. 13).",
                            &k[..1]
                        );
                        changed |= number_row(
                            ui,
                            scenario,
                            errors,
                            &key,
                            &format!("eta_{k}"),
                            &tip,
                            "arcsec",
                            0.1,
                            |s| mounting_get(&s.gyro_mounting_arcsec, k),
                            |s, v| mounting_set(&mut s.gyro_mounting_arcsec, k, v),
                        );
                    }
                });
            mounting_split_ui(ui, scenario);
        });

    egui::CollapsingHeader::new("Accelerometer mounting errors  ΔA")
        .default_open(false)
        .show(ui, |ui| {
            egui::Grid::new("accel_grid")
                .num_columns(2)
                .spacing([12.0, 3.0])
                .show(ui, |ui| {
                    for (k, what) in GYRO_KEYS {
                        let key = format!("accel_mounting_arcsec.{k}");
                        let what = what.replace("gyro", "accelerometer");
                        let tip = format!(
                        "The accelerometers' η_{k}: {what}, arcsec (within ±3600). Same layout as \
                         eq. (8); the force error is ΔA·f^b."
                    );
                        changed |= number_row(
                            ui,
                            scenario,
                            errors,
                            &key,
                            &format!("accel eta_{k}"),
                            &tip,
                            "arcsec",
                            0.1,
                            |s| mounting_get(&s.accel_mounting_arcsec, k),
                            |s, v| mounting_set(&mut s.accel_mounting_arcsec, k, v),
                        );
                    }
                });
        });

    egui::CollapsingHeader::new("IMU attitude  M = Rz(θ0)·Rot(a, θ) (eq. 9, 19)")
        .default_open(true)
        .show(ui, |ui| {
            egui::Grid::new("imu_grid")
                .num_columns(2)
                .spacing([12.0, 3.0])
                .show(ui, |ui| {
                    changed |= number_row(
                        ui,
                        scenario,
                        errors,
                        "imu.heading_deg",
                        "theta0",
                        "θ0: initial heading of body x from East toward North (eq. 19), deg.",
                        "°",
                        0.5,
                        |s| s.imu.heading_deg,
                        |s, v| s.imu.heading_deg = v,
                    );
                    changed |= number_row(
                        ui,
                        scenario,
                        errors,
                        "imu.tilt_deg",
                        "theta",
                        "θ: tilt between body z and the rotation axis, deg, 0 ..= 90. Zero is the \
                     aligned case of sec. 3.2 (eq. 20); small tilts give eq. (21).",
                        "°",
                        0.1,
                        |s| s.imu.tilt_deg,
                        |s, v| s.imu.tilt_deg = v,
                    );
                    changed |= number_row(
                    ui, scenario, errors, "imu.tilt_azimuth_deg", "psi",
                    "ψ: azimuth, from body x, of the body-horizontal axis a = [cos ψ, sin ψ, 0] \
                     the tilt turns about, deg.",
                    "°", 0.5, |s| s.imu.tilt_azimuth_deg, |s, v| s.imu.tilt_azimuth_deg = v,
                );
                });
        });

    egui::CollapsingHeader::new("Rotation scheme")
        .default_open(true)
        .show(ui, |ui| {
            changed |= scheme_ui(ui, scenario, state);
        });
    let errors = &mut state.errors;

    egui::CollapsingHeader::new("Site and run")
        .default_open(true)
        .show(ui, |ui| {
            egui::Grid::new("site_grid").num_columns(2).spacing([12.0, 3.0]).show(ui, |ui| {
                changed |= number_row(
                    ui, scenario, errors, "latitude_deg", "L",
                    "L: latitude, deg, within ±89.9. Sets ω_ie^n = [0, ω_ie cos L, ω_ie sin L] \
                     (ω_ieN, ω_ieU in the paper).",
                    "°", 0.5, |s| s.latitude_deg, |s, v| s.latitude_deg = v,
                );
                changed |= number_row(
                    ui, scenario, errors, "run.duration_h", "run length",
                    "How long the navigation error is propagated, h, > 0 and ≤ 720.",
                    "h", 0.5, |s| s.run.duration_h, |s, v| s.run.duration_h = v,
                );
                let label = ui
                    .label("Earth model")
                    .on_hover_text("wgs84: meridian and prime-vertical radii and normal gravity at L; sphere: R = 6378137 m, g = 9.80665 m/s².");
                let mut earth = scenario.earth;
                egui::ComboBox::from_id_salt("earth_model")
                    .selected_text(earth.name())
                    .show_ui(ui, |ui| {
                        for m in [EarthModel::Wgs84, EarthModel::Sphere] {
                            ui.selectable_value(&mut earth, m, m.name());
                        }
                    })
                    .response
                    .labelled_by(label.id);
                if earth != scenario.earth {
                    scenario.earth = earth;
                    changed = true;
                }
                ui.end_row();
            });
        });
    changed
}

fn mounting_split_ui(ui: &mut egui::Ui, scenario: &Scenario) {
    let split = split_orthogonal_skew(&scenario.gyro_mounting_arcsec.to_angles().matrix());
    let o = split.orthogonal_rotation_rad() * ARCSEC_PER_RAD;
    let s = split.skew_rad() * ARCSEC_PER_RAD;
    ui.add_space(4.0);
    ui.label(egui::RichText::new("Eq. (26): ΔC = orthogonal + skew").strong())
        .on_hover_text(
            "The antisymmetric part turns the whole triad by a small angle (orthogonal mounting \
             error: a suitable dual-axis scheme cancels it). The symmetric part means the axes \
             are not orthogonal (skew mounting error: no rotation relative to the local level \
             frame cancels it).",
        );
    egui::Grid::new("split_grid")
        .num_columns(4)
        .spacing([10.0, 2.0])
        .show(ui, |ui| {
            ui.label("orthogonal  v");
            ui.monospace(format!("{:+.3}", o.x));
            ui.monospace(format!("{:+.3}", o.y));
            ui.monospace(format!("{:+.3} arcsec", o.z));
            ui.end_row();
            ui.label("skew  s_xy s_xz s_yz");
            ui.monospace(format!("{:+.3}", s.x));
            ui.monospace(format!("{:+.3}", s.y));
            ui.monospace(format!("{:+.3} arcsec", s.z));
            ui.end_row();
        });
    ui.weak(
        "v: rotation vector of the antisymmetric part; s: off-diagonals of the symmetric part.",
    );
}

/// The current scheme's steps as file steps (for seeding the custom editor).
fn steps_of(scenario: &Scenario) -> Vec<StepSpec> {
    match scenario.build_scheme() {
        Ok(scheme) => scheme
            .steps()
            .iter()
            .map(|s| match *s {
                Step::Rotate {
                    axis,
                    angle_rad,
                    speed_rad_s,
                } => StepSpec::Rotate {
                    axis,
                    angle_deg: angle_rad.to_degrees(),
                    rate_deg_s: speed_rad_s.to_degrees(),
                },
                Step::Dwell { duration_s } => StepSpec::Dwell {
                    dwell_s: duration_s,
                },
            })
            .collect(),
        Err(_) => Vec::new(),
    }
}

fn preset_tooltip(p: SchemePreset) -> &'static str {
    match p {
        SchemePreset::Continuous => "One turn of +360° about the outer axis at ω, repeated: the one-direction case of sec. 3.1.",
        SchemePreset::Reversing => "+360° then −360° about the outer axis at |ω|: the forward/reverse rotation of sec. 3.1.",
        SchemePreset::FourPosition => "The WSN-7B four-position rotate-stop of conclusion (4): 270° forward, 270° back, with stops.",
        SchemePreset::DualAxis8 => "Dual-axis eight-position sequence: outer and inner 180° turns, each gimbal as far back as forward.",
        SchemePreset::DualAxis16 => "Dual-axis sixteen positions: the eight followed by the same eight reversed.",
        SchemePreset::Static => "No rotation at all: the baseline against which every scheme's auto-compensation is measured.",
        SchemePreset::Custom => "Your own list of steps: rotate a gimbal by a signed angle at a speed, or dwell.",
    }
}

fn scheme_ui(ui: &mut egui::Ui, scenario: &mut Scenario, state: &mut ControlsState) -> bool {
    let mut changed = false;
    egui::Grid::new("scheme_grid")
        .num_columns(2)
        .spacing([12.0, 3.0])
        .show(ui, |ui| {
            let label = ui.label("scheme").on_hover_text(
                "The rotation scheme: a list of steps repeated forever (physics.md).",
            );
            let mut preset = scenario.scheme.preset;
            egui::ComboBox::from_id_salt("scheme_preset")
                .selected_text(preset.name())
                .width(170.0)
                .show_ui(ui, |ui| {
                    for p in SchemePreset::ALL {
                        ui.selectable_value(&mut preset, p, p.name())
                            .on_hover_text(preset_tooltip(p));
                    }
                })
                .response
                .labelled_by(label.id)
                .on_hover_text(preset_tooltip(preset));
            ui.end_row();
            if preset != scenario.scheme.preset {
                let old = scenario.scheme.preset;
                if preset == SchemePreset::Custom {
                    let steps = if state.stashed_steps.is_empty() {
                        steps_of(scenario)
                    } else {
                        std::mem::take(&mut state.stashed_steps)
                    };
                    scenario.scheme.steps = steps;
                } else if old == SchemePreset::Custom {
                    state.stashed_steps = std::mem::take(&mut scenario.scheme.steps);
                }
                scenario.scheme.preset = preset;
                if preset != SchemePreset::Custom && scenario.scheme.rate_deg_s == 0.0 {
                    scenario.scheme.rate_deg_s = 6.0;
                }
                state.errors.retain(|k, _| !k.starts_with("scheme"));
                changed = true;
            }
            if scenario.scheme.preset.has_rate() {
                changed |= number_row(
                ui, scenario, &mut state.errors, "scheme.rate_deg_s", "omega",
                "ω: rotation rate, deg/s, nonzero, |ω| ≤ 1000. The sign is the direction: + turns \
                 counter-clockwise about U seen from above. Eq. (17)'s 2π·sign(ω)·Δ'33 term \
                 follows it.",
                "°/s", 0.1, |s| s.scheme.rate_deg_s, |s, v| s.scheme.rate_deg_s = v,
            );
                ui.label("direction");
                ui.horizontal(|ui| {
                    let positive = scenario.scheme.rate_deg_s > 0.0;
                    ui.label(if positive {
                        "+ (counter-clockwise)"
                    } else {
                        "− (clockwise)"
                    });
                    if ui
                        .button("reverse")
                        .on_hover_text("Flip the sign of ω: the direction of every turn.")
                        .clicked()
                    {
                        scenario.scheme.rate_deg_s = -scenario.scheme.rate_deg_s;
                        changed = true;
                    }
                });
                ui.end_row();
                if scenario.scheme.preset.has_stops() {
                    changed |= number_row(
                        ui,
                        scenario,
                        &mut state.errors,
                        "scheme.dwell_s",
                        "dwell",
                        "How long the IMU stops at each position, s, 0 ..= 86400.",
                        "s",
                        1.0,
                        |s| s.scheme.dwell_s,
                        |s, v| s.scheme.dwell_s = v,
                    );
                }
            }
        });
    if scenario.scheme.preset == SchemePreset::Custom {
        changed |= steps_ui(ui, scenario, &mut state.errors);
    }
    if let Ok(scheme) = scenario.build_scheme() {
        let net = scheme.net_angles();
        ui.weak(format!(
            "period T = {:.1} s; net turn per period: outer {:+.0}°, inner {:+.0}°",
            scheme.period_s(),
            net.outer_rad.to_degrees(),
            net.inner_rad.to_degrees()
        ));
    }
    changed
}

fn steps_ui(ui: &mut egui::Ui, scenario: &mut Scenario, errors: &mut FieldErrors) -> bool {
    let mut changed = false;
    let mut action: Option<(usize, &str)> = None;
    ui.label("custom steps (repeated forever):");
    let steps = scenario.scheme.steps.clone();
    egui::Grid::new("steps_grid")
        .num_columns(5)
        .spacing([6.0, 3.0])
        .show(ui, |ui| {
            for (i, step) in steps.iter().enumerate() {
                ui.label(format!("{}.", i + 1));
                match *step {
                    StepSpec::Rotate {
                        axis,
                        angle_deg,
                        rate_deg_s,
                    } => {
                        let mut axis_v = axis;
                        egui::ComboBox::from_id_salt(("step_axis", i))
                            .selected_text(axis_v.name())
                            .width(60.0)
                            .show_ui(ui, |ui| {
                                ui.selectable_value(&mut axis_v, GimbalAxis::Outer, "outer");
                                ui.selectable_value(&mut axis_v, GimbalAxis::Inner, "inner");
                            });
                        let mut a = angle_deg;
                        let ra = ui
                            .add(egui::DragValue::new(&mut a).speed(1.0).suffix(" °"))
                            .on_hover_text("Signed angle, deg: the sign is the direction.");
                        let mut r = rate_deg_s;
                        let rr = ui
                            .add(egui::DragValue::new(&mut r).speed(0.1).suffix(" °/s"))
                            .on_hover_text("Speed, deg/s, positive, ≤ 1000.");
                        if axis_v != axis || ra.changed() || rr.changed() {
                            let key = if rr.changed() {
                                "rate_deg_s"
                            } else {
                                "angle_deg"
                            };
                            changed |= try_edit(
                                scenario,
                                errors,
                                &format!("scheme.steps[{i}].{key}"),
                                |s| {
                                    s.scheme.steps[i] = StepSpec::Rotate {
                                        axis: axis_v,
                                        angle_deg: a,
                                        rate_deg_s: r,
                                    };
                                },
                            );
                        }
                    }
                    StepSpec::Dwell { dwell_s } => {
                        ui.label("dwell");
                        let mut d = dwell_s;
                        if ui
                            .add(egui::DragValue::new(&mut d).speed(1.0).suffix(" s"))
                            .on_hover_text(format!("Stop, s, > 0 and ≤ {MAX_DWELL_S}."))
                            .changed()
                        {
                            changed |= try_edit(
                                scenario,
                                errors,
                                &format!("scheme.steps[{i}].dwell_s"),
                                |s| {
                                    s.scheme.steps[i] = StepSpec::Dwell { dwell_s: d };
                                },
                            );
                        }
                        ui.label("");
                    }
                }
                ui.horizontal(|ui| {
                    if ui.small_button("up").on_hover_text("Move up").clicked() {
                        action = Some((i, "up"));
                    }
                    if ui.small_button("x").on_hover_text("Remove").clicked() {
                        action = Some((i, "remove"));
                    }
                });
                ui.end_row();
            }
        });
    for (key, message) in errors.iter().filter(|(k, _)| k.starts_with("scheme.steps")) {
        ui.colored_label(ui.visuals().error_fg_color, format!("refused: {message}"))
            .on_hover_text(key.as_str());
    }
    ui.horizontal(|ui| {
        if ui.button("+ outer turn").clicked() {
            action = Some((usize::MAX, "outer"));
        }
        if ui.button("+ inner turn").clicked() {
            action = Some((usize::MAX, "inner"));
        }
        if ui.button("+ dwell").clicked() {
            action = Some((usize::MAX, "dwell"));
        }
    });
    if let Some((i, what)) = action {
        let steps = &mut scenario.scheme.steps;
        let len = steps.len();
        match what {
            "up" if i > 0 && i < len => steps.swap(i, i - 1),
            "remove" if i < len && len > 1 => {
                steps.remove(i);
            }
            "outer" | "inner" => steps.push(StepSpec::Rotate {
                axis: if what == "outer" {
                    GimbalAxis::Outer
                } else {
                    GimbalAxis::Inner
                },
                angle_deg: 180.0,
                rate_deg_s: 10.0,
            }),
            "dwell" => steps.push(StepSpec::Dwell { dwell_s: 60.0 }),
            _ => {}
        }
        errors.retain(|k, _| !k.starts_with("scheme.steps"));
        changed = true;
    }
    changed
}
