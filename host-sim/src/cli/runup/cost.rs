//! Where a run's time went: `run.json`'s `cost` (docs/output.md, docs/performance.md).

/// Wall time of a run's phases, s (run.json's `cost.wall_s`). Those of this process: a
/// resumed run's phases before the checkpoint are in its total, not here.
#[derive(Clone, Copy, Debug, Default, serde::Serialize)]
pub(super) struct Phases {
    /// Building the model: rotor reduction, films, static equilibrium, consistent start.
    pub(super) setup_s: f64,
    /// The integrator's steps, rejected attempts included (the films, the iteration
    /// matrix and the thermal updates inside, itemised in [`RunCost`]).
    pub(super) stepping_s: f64,
    /// Sampling the accepted steps into `timeseries.csv`.
    pub(super) recording_s: f64,
    /// Writing checkpoints.
    pub(super) checkpoints_s: f64,
    /// Spectrogram, figures, plots, summary and report page (`None` until they are done:
    /// summary.json's copy has none).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) post_s: Option<f64>,
}

/// Where a run's time went: run.json's `cost` (docs/output.md).
#[derive(Clone, Debug, serde::Serialize)]
pub(super) struct RunCost {
    /// Total wall time of the run, s (a resumed run's earlier processes included).
    total_s: f64,
    /// Wall time by phase.
    pub(super) wall_s: Phases,
    /// Of the stepping: time waiting for film solves, by kind, with their counts and kernel
    /// Newton iterations (over the whole run, a resumed run's included).
    film_solves: std::collections::BTreeMap<&'static str, crate::runup::SolveCounts>,
    /// Each film's solves, kernel iterations and CPU time, s (the films of an evaluation
    /// run in parallel: the spread shows the load balance over the cores).
    films: std::collections::BTreeMap<String, crate::runup::SolveCounts>,
    /// Of the stepping: LU factorisations of the step's iteration matrix and their time, s.
    factorisations: u64,
    factor_s: f64,
    /// Of the stepping: the thermal state's updates, s.
    thermal_s: f64,
    /// Of the stepping: the rest (the step equations' residuals and solves, the error
    /// control, the bookkeeping), s.
    other_stepping_s: f64,
    /// Accepted steps and rejected attempts.
    steps: u64,
    rejected_steps: u64,
    /// Newton iterations of the step equations and film re-linearisations among them.
    newton_iterations: u64,
    jacobian_refreshes: u64,
    /// Means per accepted step: film solves (all films), kernel iterations, step Newton
    /// iterations.
    per_step: PerStep,
}

/// Means per accepted step.
#[derive(Clone, Copy, Debug, serde::Serialize)]
struct PerStep {
    film_solves: f64,
    kernel_iterations: f64,
    newton_iterations: f64,
    /// Wall time of one accepted step (rejected attempts shared out), ms.
    wall_ms: f64,
}

impl RunCost {
    pub(super) fn new(
        st: &crate::runup::RunStats,
        names: &[String],
        wall_s: Phases,
        total_s: f64,
    ) -> Self {
        use crate::runup::SolveKind;
        let film_solves = SolveKind::ALL
            .iter()
            .map(|&k| (k.key(), st.film_solves_by_kind[k as usize]))
            .collect();
        let stepping_films: f64 = st.film_solves_by_kind[1..].iter().map(|c| c.wall_s).sum();
        let steps = st.steps.max(1) as f64;
        let kernel: u64 = st
            .film_solves_by_kind
            .iter()
            .map(|c| c.kernel_iterations)
            .sum();
        Self {
            total_s,
            wall_s,
            film_solves,
            films: names
                .iter()
                .cloned()
                .zip(st.film_solves_by_film.iter().copied())
                .collect(),
            factorisations: st.factorisations,
            factor_s: st.factor_seconds,
            thermal_s: st.thermal_seconds,
            other_stepping_s: (wall_s.stepping_s
                - stepping_films
                - st.factor_seconds
                - st.thermal_seconds)
                .max(0.0),
            steps: st.steps,
            rejected_steps: st.rejected_steps,
            newton_iterations: st.newton_iterations,
            jacobian_refreshes: st.jacobian_refreshes,
            per_step: PerStep {
                film_solves: st.film_solves as f64 / steps,
                kernel_iterations: kernel as f64 / steps,
                newton_iterations: st.newton_iterations as f64 / steps,
                wall_ms: 1e3 * wall_s.stepping_s / steps,
            },
        }
    }
}
