//! "Nice" axis ticks: steps of 1, 2 or 5 times a power of ten; the colour bar's ticks; the
//! scale bar's length.

use apf_core::analysis::{HeatScale, HeatScaling};

/// Tick values covering [`lo`, `hi`] with about `target` intervals, ascending.
/// Empty when the range is empty or not finite.
pub fn nice_ticks(lo: f64, hi: f64, target: usize) -> Vec<f64> {
    if !(lo.is_finite() && hi.is_finite()) || hi <= lo || target == 0 {
        return Vec::new();
    }
    let raw = (hi - lo) / target as f64;
    let magnitude = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * magnitude)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * magnitude);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

/// Labels of values this large are in exponent form (`2.4e7`): their digits would run
/// together on a colour bar (`15237000 24000000` …).
const EXPONENT_FROM: f64 = 1e5;

/// `value` in exponent form with `digits` significant digits and no needless zeros: `2.4e7`,
/// `3e5`, `-1.52e6`.
fn exponent_label(value: f64, digits: usize) -> String {
    let text = format!("{:.*e}", digits.saturating_sub(1), value);
    match text.split_once('e') {
        Some((mantissa, exponent)) if mantissa.contains('.') => {
            let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
            format!("{mantissa}e{exponent}")
        }
        _ => text,
    }
}

/// A tick label without needless digits; from 10⁵ on, in exponent form with the
/// digits `step` resolves (at most four).
pub fn tick_label(value: f64, step: f64) -> String {
    if value.abs() >= EXPONENT_FROM && value.is_finite() {
        let digits = if step > 0.0 && step.is_finite() {
            (value.abs().log10().floor() - step.log10().floor() + 1.0).clamp(1.0, 4.0) as usize
        } else {
            4
        };
        return exponent_label(value, digits);
    }
    let decimals = if step >= 1.0 {
        0
    } else {
        (-step.log10().floor()) as usize
    };
    let text = format!("{value:.decimals$}");
    if text == "-0"
        || text.chars().all(|c| c == '-' || c == '0' || c == '.') && text.starts_with('-')
    {
        text.trim_start_matches('-').to_owned()
    } else {
        text
    }
}

/// The ticks of a colour bar of `length` pixels for `scale`, each as (position in [0, 1],
/// label), leaving out any closer than `min_gap` pixels to the one before it; the figure's
/// colour bar and the canvas's share them. A clamped (linear) scale gets about `target` nice
/// values of U_t and its low end; a log scale gets its ends and `target − 1` values evenly
/// spaced along the bar, each rounded to two significant digits, so that the ticks spread over
/// the bar as the colours do.
pub fn heat_ticks(
    scale: &HeatScale,
    target: usize,
    length: f64,
    min_gap: f64,
) -> Vec<(f64, String)> {
    let values: Vec<(f64, String)> = match scale.scaling {
        HeatScaling::Clamped => {
            let ticks = nice_ticks(scale.low, scale.high, target);
            let step = ticks.get(1).zip(ticks.first()).map_or(1.0, |(b, a)| b - a);
            ticks
                .into_iter()
                .chain(std::iter::once(scale.low))
                .map(|v| (v, tick_label(v, step.min(0.1))))
                .collect()
        }
        HeatScaling::Log => {
            let inner = (1..target.max(1)).map(|k| {
                let t = k as f64 / target as f64;
                significant(scale.value_at(t), 2)
            });
            // The low end to the precision of a hundredth of the range: the minimum of U_t is
            // often a hair from zero, and its digits are noise next to the range.
            let low = (
                scale.low,
                tick_label(scale.low, 0.01 * (scale.high - scale.low)),
            );
            std::iter::once(low)
                .chain(
                    inner
                        .chain(std::iter::once(scale.high))
                        .map(|v| (v, significant_label(v))),
                )
                .collect()
        }
    };
    let mut last = f64::NEG_INFINITY;
    let mut out = Vec::new();
    for (value, label) in values {
        let position = scale.position(value);
        if (position * length - last).abs() < min_gap {
            continue;
        }
        last = position * length;
        out.push((position, label));
    }
    out
}

pub use apf_core::text::significant;

/// A label with two significant digits and no needless ones: `0.035`, `1.2`, `46`.
fn significant_label(value: f64) -> String {
    let value = significant(value, 2);
    if value == 0.0 || !value.is_finite() {
        return "0".to_owned();
    }
    if value.abs() >= EXPONENT_FROM {
        return exponent_label(value, 2);
    }
    let decimals = (1 - value.abs().log10().floor() as i32).max(0) as usize;
    let text = format!("{value:.decimals$}");
    let text = if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        text
    };
    if text == "-0" { "0".to_owned() } else { text }
}

/// The "nice" length (1, 2 or 5 times a power of ten) nearest to `target` on a log scale, for a
/// scale bar; `None` when `target` is not a positive finite number.
pub fn nice_length(target: f64) -> Option<f64> {
    if !(target.is_finite() && target > 0.0) {
        return None;
    }
    let magnitude = 10f64.powf(target.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * magnitude)
        .min_by(|a, b| (a / target).ln().abs().total_cmp(&(b / target).ln().abs()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn large_labels_are_in_exponent_form() {
        assert_eq!(significant_label(24_123_456.0), "2.4e7");
        assert_eq!(significant_label(300_000.0), "3e5");
        assert_eq!(significant_label(99_999.0), "1e5", "rounded first");
        assert_eq!(significant_label(12_345.0), "12000");
        assert_eq!(significant_label(46.0), "46");
        assert_eq!(tick_label(15_237_123.0, 1e5), "1.52e7");
        assert_eq!(tick_label(15_237_123.0, 1e2), "1.524e7");
        assert_eq!(tick_label(-2e6, 5e5), "-2e6");
        assert_eq!(tick_label(10_000.0, 1000.0), "10000");
        assert_eq!(tick_label(2e5, f64::NAN), "2e5");
    }

    #[test]
    fn ticks_are_nice() {
        assert_eq!(
            nice_ticks(0.0, 1.0, 5),
            vec![0.0, 0.2, 0.4, 0.6000000000000001, 0.8, 1.0]
        );
        assert_eq!(nice_ticks(-0.7, 3.1, 4), vec![0.0, 1.0, 2.0, 3.0]);
        assert!(nice_ticks(1.0, 1.0, 4).is_empty());
        assert_eq!(tick_label(-0.0, 0.5), "0.0");
        assert_eq!(tick_label(2.5, 0.5), "2.5");
        assert_eq!(nice_length(0.65), Some(0.5));
        assert_eq!(nice_length(0.3), Some(0.2));
        assert_eq!(nice_length(0.8), Some(1.0));
        assert_eq!(nice_length(140.0), Some(100.0));
        assert_eq!(nice_length(0.0), None);
        assert_eq!(significant_label(0.03456), "0.035");
        assert_eq!(significant_label(1.234), "1.2");
        assert_eq!(significant_label(46.2), "46");
        assert_eq!(significant_label(2.0), "2");
        assert_eq!(significant_label(-0.0001), "-0.0001");
    }

    #[test]
    fn log_ticks_spread_along_the_bar() {
        let scale = HeatScale {
            scaling: HeatScaling::Log,
            low: 0.0,
            high: 4.0,
            knee: 0.1,
        };
        let ticks = heat_ticks(&scale, 4, 200.0, 10.0);
        assert_eq!(ticks.len(), 5, "{ticks:?}");
        assert_eq!(ticks[0], (0.0, "0.00".to_owned()));
        assert_eq!(ticks[4], (1.0, "4".to_owned()));
        for pair in ticks.windows(2) {
            let gap = pair[1].0 - pair[0].0;
            assert!((0.15..0.35).contains(&gap), "{ticks:?}");
        }
    }
}
