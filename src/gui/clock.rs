//! Wall-clock time for time boxes (a frame's budget for engine work), on every platform.

/// Wall-clock milliseconds from an arbitrary origin (`std::time::Instant` panics on wasm).
pub fn now_ms() -> f64 {
    #[cfg(target_arch = "wasm32")]
    {
        js_sys::Date::now()
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        use std::sync::OnceLock;
        use std::time::Instant;
        static ORIGIN: OnceLock<Instant> = OnceLock::new();
        ORIGIN.get_or_init(Instant::now).elapsed().as_secs_f64() * 1000.0
    }
}

/// Engine work one frame may take, ms: the browser's limit for a task that keeps a page live.
pub const FRAME_ENGINE_BUDGET_MS: f64 = 50.0;

/// How long the app's frames spent, ms: in all of the app's update, and in engine work (runs
/// walked, design-view runs stepped). The web build must keep each frame's engine work within
/// [`FRAME_ENGINE_BUDGET_MS`]; the browser test reads these through `status()`.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct FrameTimes {
    /// Frames counted.
    pub frames: u64,
    /// The longest engine work in one frame, ms.
    pub engine_ms_longest: f64,
    /// Engine work in all frames, ms.
    pub engine_ms_total: f64,
    /// Frames whose engine work took longer than [`FRAME_ENGINE_BUDGET_MS`].
    pub frames_over_budget: u64,
    /// The longest update of one frame (the app's own work, before egui paints), ms.
    pub update_ms_longest: f64,
    /// Engine work so far in the frame being built, ms.
    #[serde(skip)]
    engine_ms_open: f64,
}

impl FrameTimes {
    /// Runs `work` (engine work) and counts its wall time in the frame being built.
    pub fn time_engine<T>(&mut self, work: impl FnOnce() -> T) -> T {
        let started_ms = now_ms();
        let out = work();
        self.engine_ms_open += now_ms() - started_ms;
        out
    }

    /// Ends a frame whose update took `update_ms`.
    pub fn end_frame(&mut self, update_ms: f64) {
        self.frames += 1;
        self.engine_ms_longest = self.engine_ms_longest.max(self.engine_ms_open);
        self.engine_ms_total += self.engine_ms_open;
        if self.engine_ms_open > FRAME_ENGINE_BUDGET_MS {
            self.frames_over_budget += 1;
        }
        self.update_ms_longest = self.update_ms_longest.max(update_ms);
        self.engine_ms_open = 0.0;
    }
}
