//! The Monte Carlo check of the error budget: random draws of every term (nominal plus sigma
//! times a standard normal draw, independently), each run through the full engine, not through
//! the linear responses of [`super::budget`].

use super::par_map;
use crate::engine::navigation::NavErrorState;
use crate::engine::simulation::simulate;
use crate::scenario::{ErrorTerm, FieldError, Scenario};
use rand::SeedableRng;
use rand_distr::{Distribution, StandardNormal};

/// Default number of draws.
pub const DEFAULT_DRAWS: usize = 1000;

/// The final states of the draws.
#[derive(Clone, Debug, PartialEq)]
pub struct MonteCarlo {
    /// Final navigation error state of each draw.
    pub finals: Vec<NavErrorState>,
    /// Final position error of each draw, m.
    pub position_errors_m: Vec<f64>,
}

/// Draw `index` of a Monte Carlo run seeded by `seed`: each term with a nonzero sigma at its
/// value plus `sigma * z`, `z` standard normal. Each draw has its own generator (seeded by
/// `seed` and `index`), so the draws do not depend on how they are split across threads or
/// frames.
pub fn draw(scenario: &Scenario, seed: u64, index: usize) -> Scenario {
    let mut rng = rand::rngs::StdRng::seed_from_u64(
        seed ^ (index as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15),
    );
    let mut s = scenario.clone();
    for term in ErrorTerm::all() {
        let sigma = scenario.sigma(term);
        if sigma > 0.0 {
            let z: f64 = StandardNormal.sample(&mut rng);
            let max = term.table.max_abs();
            // A draw past the file's range would be refused by the controls; keep it inside.
            *s.value_mut(term) = (scenario.value(term) + sigma * z).clamp(-max, max);
        }
    }
    s
}

/// Runs one draw to its end state.
pub fn run_draw(
    scenario: &Scenario,
    seed: u64,
    index: usize,
) -> Result<(NavErrorState, f64), FieldError> {
    let input = draw(scenario, seed, index).to_input()?;
    let out = simulate(&input, 2).final_sample;
    Ok((out.state, out.position_error_m))
}

/// `draws` runs (across the cores natively).
pub fn monte_carlo(scenario: &Scenario, draws: usize, seed: u64) -> Result<MonteCarlo, FieldError> {
    let indices: Vec<usize> = (0..draws).collect();
    let results = par_map(&indices, |&i| run_draw(scenario, seed, i))
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;
    let (finals, position_errors_m) = results.into_iter().unzip();
    Ok(MonteCarlo {
        finals,
        position_errors_m,
    })
}
