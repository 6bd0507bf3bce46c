//! Monte Carlo realisations of the random sensor errors (`docs/model.md`, "Random sensor
//! errors"): the check of [`super::covariance`] by sampling. Each draw walks the same pieces
//! with the same discrete-time equivalents, `z -> T z + F n` with `n` a fresh standard normal
//! vector per piece and source (so each piece's noise is jointly Gaussian with exactly the
//! covariance `F F^T` the propagation adds), from `z = 0` but for a Gauss-Markov bias, drawn
//! from its steady state `N(0, s^2)`. The draws are seeded (`rand`'s `StdRng`, no OS entropy),
//! so a draw is the same on every platform and run.

use super::markov_quadrature::MARKOV_NOISE_DIM;
use super::navigation::{NavErrorState, STATE_DIM};
use super::noise_discretisation::{AugVector, NoiseDiscretisation, NoiseVisitor, PieceNoise, BIAS};
use super::random_errors::{NoiseSource, RandomErrors, RandomErrorsError, SourceStrength};
use super::simulation::{PropagationOptions, SimulationInput};
use nalgebra::SVector;
use rand::SeedableRng;
use rand_distr::{Distribution, StandardNormal};

/// The discrete-time equivalents of a run's pieces, kept for drawing realisations: one cycle's
/// when the forcing repeats with it (the draws walk it again and again), else every piece's.
pub struct NoiseRealisations {
    sources: Vec<(NoiseSource, SourceStrength)>,
    /// The parts of one cycle, each with one equivalent per source.
    cycle: Vec<Vec<PieceNoise>>,
    /// How many times the cycle is walked.
    cycles: usize,
    /// The parts after the last whole cycle (the whole run when the forcing does not repeat).
    tail: Vec<Vec<PieceNoise>>,
}

/// Records the parts a walk visits.
#[derive(Default)]
struct Recorder {
    parts: Vec<Vec<PieceNoise>>,
}

impl NoiseVisitor for Recorder {
    fn part(&mut self, noise: &[PieceNoise]) {
        self.parts.push(noise.to_vec());
    }
}

impl NoiseRealisations {
    /// The run of `input` under `sources` of `errors`, its pieces as the covariance takes them.
    /// It keeps about 1.8 kB per piece and source (for a run that does not repeat, every
    /// piece of the run): it is meant for checks, not for a budget.
    pub fn new(
        input: &SimulationInput,
        errors: &RandomErrors,
        sources: &[NoiseSource],
    ) -> Result<Self, RandomErrorsError> {
        let disc =
            NoiseDiscretisation::new(input, errors, sources, &PropagationOptions::default())?;
        let whole = disc.whole_cycles();
        let mut cycle = Recorder::default();
        let mut tail = Recorder::default();
        let (cycles, mut next) = if disc.layout().repeats && whole > 0 {
            disc.walk_cycle(0, &mut cycle);
            (whole, whole)
        } else {
            (0, 0)
        };
        while !disc.walk_cycle(next, &mut tail) {
            next += 1;
        }
        Ok(Self {
            sources: disc.sources().to_vec(),
            cycle: cycle.parts,
            cycles,
            tail: tail.parts,
        })
    }

    /// One realisation: each source's state at the end of the run (the navigation error and,
    /// last, a Gauss-Markov source's bias), in the order of the sources asked for.
    pub fn draw(&self, seed: u64) -> Vec<AugVector> {
        let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
        let mut normal = move || -> f64 { StandardNormal.sample(&mut rng) };
        let mut z: Vec<AugVector> = self
            .sources
            .iter()
            .map(|(_, strength)| {
                let mut z = AugVector::zeros();
                if let SourceStrength::Markov { sigma, .. } = *strength {
                    z[BIAS] = sigma * normal();
                }
                z
            })
            .collect();
        let mut step = |parts: &[Vec<PieceNoise>]| {
            for part in parts {
                for (zs, noise) in z.iter_mut().zip(part) {
                    let n = SVector::<f64, MARKOV_NOISE_DIM>::from_fn(|_, _| normal());
                    *zs = noise.transition * *zs + noise.factor * n;
                }
            }
        };
        for _ in 0..self.cycles {
            step(&self.cycle);
        }
        step(&self.tail);
        z
    }

    /// One realisation's navigation error at the end of the run, all the sources together.
    pub fn draw_total(&self, seed: u64) -> NavErrorState {
        let sum = self
            .draw(seed)
            .iter()
            .fold(SVector::<f64, STATE_DIM>::zeros(), |acc, z| {
                acc + z.fixed_rows::<STATE_DIM>(0)
            });
        NavErrorState::from_vector(&sum)
    }
}
