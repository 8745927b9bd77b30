//! The playback of the simulated run on a fixed simulated clock, decoupled from the frame rate.

use crate::command::PlaybackCommand;

/// Where the playback is.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Playback {
    /// The shown time, in simulated seconds.
    pub time: f64,
    /// Whether it runs.
    pub playing: bool,
}

/// The longest frame interval the playback advances by, in seconds: a tab woken after a pause
/// does not jump to the end, and down to 4 frames a second (a software renderer, a weak laptop)
/// the playback keeps the speed it is set to (at 0.1 s, 9 frames a second played "4×" at 2.7×).
const MAX_STEP: f64 = 0.25;

impl Playback {
    /// Carries out a command for a run that ends at `end` seconds.
    pub fn apply(&mut self, command: PlaybackCommand, end: f64) {
        match command {
            PlaybackCommand::TogglePlay => {
                if !self.playing && self.time >= end {
                    self.time = 0.0;
                }
                self.playing = !self.playing && end > 0.0;
            }
            PlaybackCommand::Reset => *self = Self::default(),
            PlaybackCommand::Step(dt) => {
                let dt = if dt.is_finite() { dt.max(0.0) } else { 0.0 };
                self.time = (self.time + dt).min(end);
                self.playing = false;
            }
            PlaybackCommand::Seek(t) => {
                self.time = if t.is_finite() {
                    t.clamp(0.0, end)
                } else {
                    0.0
                };
                self.playing = false;
            }
        }
    }

    /// Advances by `dt` real seconds at `speed` simulated seconds per second; at `end` it stops,
    /// or starts again from 0 when `looping`. Returns whether it still plays.
    pub fn advance(&mut self, dt: f64, speed: f64, end: f64, looping: bool) -> bool {
        if !self.playing {
            return false;
        }
        self.time += dt.clamp(0.0, MAX_STEP) * speed;
        if self.time >= end {
            if looping && end > 0.0 {
                self.time %= end;
            } else {
                self.time = end;
                self.playing = false;
            }
        }
        self.playing
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn play_runs_to_the_end_and_restarts_from_zero() {
        let mut playback = Playback::default();
        playback.apply(PlaybackCommand::TogglePlay, 10.0);
        assert!(playback.playing);
        // Sixty frames of 1/60 s at 4×: 4 simulated seconds, still playing.
        for _ in 0..60 {
            assert!(playback.advance(1.0 / 60.0, 4.0, 10.0, false));
        }
        assert!((playback.time - 4.0).abs() < 1e-9);
        // A long pause advances by at most MAX_STEP.
        playback.advance(30.0, 4.0, 10.0, false);
        assert!((playback.time - 5.0).abs() < 1e-9);
        while playback.advance(0.05, 4.0, 10.0, false) {}
        assert_eq!(playback.time, 10.0);
        assert!(!playback.playing);
        playback.apply(PlaybackCommand::TogglePlay, 10.0);
        assert_eq!(playback.time, 0.0);
        assert!(playback.playing);
        playback.apply(PlaybackCommand::Seek(f64::NAN), 10.0);
        assert_eq!(playback, Playback::default());
        // A run of no length does not play.
        playback.apply(PlaybackCommand::TogglePlay, 0.0);
        assert!(!playback.playing);
        // A step moves one tick and pauses; it stops at the end.
        playback.apply(PlaybackCommand::Step(0.5), 10.0);
        assert_eq!((playback.time, playback.playing), (0.5, false));
        playback.apply(PlaybackCommand::Step(20.0), 10.0);
        assert_eq!(playback.time, 10.0);
        // Looping wraps around the end and keeps playing.
        playback.apply(PlaybackCommand::Seek(9.9), 10.0);
        playback.apply(PlaybackCommand::TogglePlay, 10.0);
        assert!(playback.advance(0.05, 4.0, 10.0, true));
        assert!((playback.time - 0.1).abs() < 1e-9, "{}", playback.time);
    }
}
