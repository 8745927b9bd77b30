//! Per-frame timing, measured with a clock in the viewer (never in the core), for the status bar
//! and the test hook.

use web_time::Instant;

/// How many recent frames the medians are taken over.
const WINDOW: usize = 120;

/// Frame timings.
#[derive(Clone, Debug, Default)]
pub struct FrameStats {
    /// The compute time of the last frame that recomputed something, in ms.
    pub compute_ms: f64,
    /// Recent compute times of frames that recomputed, in ms.
    recent_compute: Vec<f64>,
    /// Recent frame intervals, in seconds.
    recent_dt: Vec<f64>,
    /// The last frame's start.
    last_frame: Option<Instant>,
    /// The number of grid nodes along x and y last drawn.
    pub grid_nodes: [usize; 2],
    /// The longest time one frame spent on background jobs, in ms.
    pub jobs_ms: f64,
    /// Whether the last frame drew at the draft detail (so a refined frame must follow).
    pub draft: bool,
    /// How many frames have begun: a test divides a span of time by the frames in it.
    pub frames: u64,
}

fn median(values: &[f64]) -> f64 {
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    sorted.get(sorted.len() / 2).copied().unwrap_or(0.0)
}

fn push_window(values: &mut Vec<f64>, value: f64) {
    values.push(value);
    if values.len() > WINDOW {
        values.drain(..values.len() - WINDOW);
    }
}

impl FrameStats {
    /// Marks the start of a frame.
    pub fn begin(&mut self) {
        let now = Instant::now();
        self.frames += 1;
        if let Some(last) = self.last_frame {
            push_window(&mut self.recent_dt, now.duration_since(last).as_secs_f64());
        }
        self.last_frame = Some(now);
    }

    /// Records the time of a frame that recomputed derived data.
    pub fn record_compute(&mut self, ms: f64) {
        self.compute_ms = ms;
        push_window(&mut self.recent_compute, ms);
    }

    /// The median compute time over recent recomputing frames, in ms.
    pub fn median_compute_ms(&self) -> f64 {
        median(&self.recent_compute)
    }

    /// Frames per second from the median recent frame interval, over active frames only (egui
    /// sleeps when nothing changes; gaps over 0.25 s are idle time, not frames).
    pub fn fps(&self) -> f64 {
        let active: Vec<f64> = self
            .recent_dt
            .iter()
            .copied()
            .filter(|dt| *dt < 0.25)
            .collect();
        let dt = median(&active);
        if dt > 0.0 { 1.0 / dt } else { 0.0 }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn medians_over_a_bounded_window() {
        let mut stats = FrameStats::default();
        for k in 0..500 {
            stats.record_compute(f64::from(k));
        }
        // The window keeps the last 120 values, 380..500: median 440.
        assert_eq!(stats.median_compute_ms(), 440.0);
        assert_eq!(stats.compute_ms, 499.0);
        assert_eq!(FrameStats::default().fps(), 0.0);
    }
}
