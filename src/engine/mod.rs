//! The physics of rins-explorer: how the errors of the gyros and accelerometers (bias, scale
//! factor, asymmetry and, the paper's subject, mounting) drive the navigation errors of a
//! rotating inertial navigation system.
//!
//! It implements Yuan, Rao and Liao, "Mounting error analysis for rotating inertial navigation
//! system with optical gyroscopes" (Systems Engineering and Electronics, 2010), with the
//! conventions and the erratum written down in `docs/model.md`. Equation numbers in the docs are the paper's.
//!
//! Frames are in the names: `_n` is East-North-Up, `_b` the IMU body; `c_b_n` maps body to
//! navigation components. Units are in the names too (`_rad`, `_rad_s`, `_m`, `_s`).
//!
//! The path of a run:
//! 1. [`mounting`]: six angles to the mounting matrix `dC` (eq. 8), its orthogonal and skew
//!    parts (eq. 26);
//! 2. [`sensor_errors`]: the whole budget (bias, scale factor, asymmetry, mounting), the rate
//!    error `dw^b` and force error `df^b` in the body frame;
//! 3. [`attitude`]: the initial attitude `M` (eq. 9, 19) and the gimbal chain
//!    `C_b^n = L(t) R(t) M`;
//! 4. [`scheme`]: gimbal angles and rates at any time from a list of steps;
//! 5. [`drift`]: `eps^n(t)` and `nabla^n(t)` (eq. 14), and the closed forms (eq. 17-25);
//! 6. [`vehicle`]: the vehicle's attitude (sway, course changes, heading isolation) under the
//!    gimbals, `C_b^n = C_v^n L(t) R(t) M`;
//! 7. [`navigation`] and [`simulation`]: the error model at a fixed site over the run.
//!
//! The random sensor errors (angle and velocity random walk, Gauss-Markov biases) take the same
//! pieces: [`random_errors`] names them, [`markov_quadrature`] integrates a Gauss-Markov bias
//! over a piece, [`noise_discretisation`] gives each piece's discrete-time equivalent,
//! [`covariance`] propagates the navigation error's covariance over the run and
//! [`noise_draws`] draws Monte Carlo realisations of it.
//!
//! [`earth`] holds the Earth's rate, radii and gravity, [`units`] every conversion factor.
//! The engine knows nothing of a GUI, a file format or a clock.

pub mod attitude;
pub mod covariance;
pub mod drift;
pub mod earth;
pub mod markov_quadrature;
pub mod mounting;
pub mod navigation;
pub mod noise_discretisation;
pub mod noise_draws;
pub mod piece_angles;
pub mod random_errors;
pub mod scheme;
pub mod sensor_errors;
pub mod simulation;
pub mod strapdown;
pub mod units;
pub mod vehicle;
