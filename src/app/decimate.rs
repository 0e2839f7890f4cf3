//! How the live plots thin their lines before egui_plot draws them: a run's samples as their
//! envelope (about a point per pixel, spikes kept), then the polyline simplified to the points
//! that change what is drawn by more than a fraction of a pixel. egui_plot transforms and egui
//! tessellates every point it is given, and a point per pixel of a smooth curve was most of
//! the plots' cost in a frame.

/// How far, in points of the screen, a simplified line may pass from a point it dropped. A
/// line is 1.5 points wide and anti-aliased: a fifth of a point is not visible.
pub const TOLERANCE_PT: f64 = 0.2;

/// The scale lines are simplified at, for one plot: the finer of the plot's in its last frame
/// and the one that fits the lines' span into the space the plot may take (the plot shows at
/// least their span, in at most that space: never coarser than the plot's own).
#[derive(Debug, Default, Clone, Copy)]
pub struct PlotScale {
    /// Points of screen per unit of x and of y in the last frame.
    last: Option<[f64; 2]>,
}

impl PlotScale {
    /// The scale for `lines` (time, value) in a plot of at most `size` points.
    pub fn of<'a>(
        &self,
        lines: impl Iterator<Item = &'a [[f64; 2]]> + Clone,
        size: [f32; 2],
    ) -> [f64; 2] {
        [0, 1].map(|axis| {
            let (lo, hi) = lines
                .clone()
                .flatten()
                .map(|p| p[axis])
                .filter(|v| v.is_finite())
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
                    (l.min(v), h.max(v))
                });
            let fitted = f64::from(size[axis]) / (hi - lo);
            let last = self.last.map_or(0.0, |s| s[axis]);
            if fitted.is_finite() {
                fitted.max(last)
            } else {
                last
            }
        })
    }

    /// Remembers the plot's scale in this frame.
    pub fn remember(&mut self, transform: &egui_plot::PlotTransform) {
        let [x, y] = transform.dpos_dvalue();
        self.last = Some([x.abs(), y.abs()]);
    }
}

/// The tolerance [`simplify`] takes, in the plot's points, for `pixels_per_point`.
pub fn tolerance(pixels_per_point: f32) -> f64 {
    TOLERANCE_PT / f64::from(pixels_per_point.max(1.0))
}

/// The run of samples [`envelope`] draws as two points, for `n` samples across `width_px`
/// pixels: one point per pixel or so; 1 (every sample) when they are fewer.
pub fn envelope_bucket(n: usize, width_px: f32) -> usize {
    let width = f64::from(width_px.max(50.0));
    ((2 * n) as f64 / width).ceil().max(1.0) as usize
}

/// The samples' values as plot points: every one when `bucket` is 1 or 2, else per run of
/// `bucket` samples its lowest and its highest value, in time order (a non-finite value, a
/// gap in the line, is kept as it is). The first and the last sample are always kept.
pub fn envelope(
    samples: &[crate::run::Sample],
    read: impl Fn(&crate::run::Sample) -> f64,
    bucket: usize,
) -> Vec<[f64; 2]> {
    use std::cmp::Ordering::Less;
    if bucket <= 2 {
        return samples.iter().map(|s| [s.time_s, read(s)]).collect();
    }
    let mut out = Vec::with_capacity(2 * samples.len() / bucket + 2);
    for run in samples.chunks(bucket) {
        // One pass: the first lowest, the last highest, or the first gap.
        let first = [run[0].time_s, read(&run[0])];
        let (mut lo, mut hi) = (first, first);
        let mut gap = (!first[1].is_finite()).then_some(first);
        for s in &run[1..] {
            if gap.is_some() {
                break;
            }
            let p = [s.time_s, read(s)];
            if !p[1].is_finite() {
                gap = Some(p);
            } else if p[1].total_cmp(&lo[1]) == Less {
                lo = p;
            } else if p[1].total_cmp(&hi[1]) != Less {
                hi = p;
            }
        }
        if let Some(gap) = gap {
            out.push(gap);
        } else if lo[0] == hi[0] {
            out.push(lo);
        } else if lo[0] < hi[0] {
            out.extend([lo, hi]);
        } else {
            out.extend([hi, lo]);
        }
    }
    if let (Some(last), Some(s)) = (out.last(), samples.last())
        && last[0] != s.time_s
    {
        out.push([s.time_s, read(s)]);
    }
    out
}

/// The polyline through `points` (x increasing) with every point dropped that lies within
/// `tolerance` of the line drawn without it, distances measured after scaling x and y by
/// `scale` (a plot's points of screen per unit). What is kept is a subset of the points, the
/// first and the last of each finite run among them; a non-finite value (a gap) is kept as it
/// is. With a scale or tolerance that is not positive and finite, every point.
///
/// A cone of directions from the last kept point (sleeve fitting, one pass): each point
/// narrows it to the directions passing within `tolerance` of it; the first point outside it,
/// or nearer than one already inside, ends the segment at the last point inside, where the
/// next segment starts (a point within `tolerance` of the anchor needs no direction).
pub fn simplify(points: &[[f64; 2]], scale: [f64; 2], tolerance: f64) -> Vec<[f64; 2]> {
    let valid = |v: f64| v.is_finite() && v > 0.0;
    if points.len() < 3 || !valid(tolerance) || !valid(scale[0]) || !valid(scale[1]) {
        return points.to_vec();
    }
    let mut out = Vec::new();
    let mut start = 0;
    for (i, p) in points.iter().enumerate() {
        if !(p[0].is_finite() && p[1].is_finite()) {
            simplify_run(&points[start..i], scale, tolerance, &mut out);
            out.push(*p);
            start = i + 1;
        }
    }
    simplify_run(&points[start..], scale, tolerance, &mut out);
    out
}

/// [`simplify`] of a run of finite points, appended to `out`.
fn simplify_run(run: &[[f64; 2]], scale: [f64; 2], tolerance: f64, out: &mut Vec<[f64; 2]>) {
    let Some(first) = run.first() else {
        return;
    };
    out.push(*first);
    let cross = |a: [f64; 2], b: [f64; 2]| a[0] * b[1] - a[1] * b[0];
    let mut anchor = 0;
    // The cone's edges (directions, counter-clockwise from `lo` to `hi`); none: any direction.
    let mut cone: Option<([f64; 2], [f64; 2])> = None;
    // The last point inside the cone (where the segment may end), and the farthest from the
    // anchor of those inside it (squared).
    let mut end = anchor;
    let mut reach2 = 0.0_f64;
    let mut k = 1;
    loop {
        if k < run.len() {
            let d = [
                (run[k][0] - run[anchor][0]) * scale[0],
                (run[k][1] - run[anchor][1]) * scale[1],
            ];
            let r2 = d[0] * d[0] + d[1] * d[1];
            if r2 <= tolerance * tolerance {
                // Any line from the anchor passes this near it.
                k += 1;
                continue;
            }
            let inside = cone.is_none_or(|(lo, hi)| cross(lo, d) >= 0.0 && cross(d, hi) >= 0.0);
            if inside && r2 >= reach2 {
                // The two directions that pass `tolerance` from this point: d turned by the
                // angle whose sine is tolerance / |d|, either way (both times |d|: only the
                // direction matters).
                let (s, c) = (tolerance, (r2 - tolerance * tolerance).sqrt());
                let lo_k = [c * d[0] + s * d[1], -s * d[0] + c * d[1]];
                let hi_k = [c * d[0] - s * d[1], s * d[0] + c * d[1]];
                cone = Some(match cone {
                    None => (lo_k, hi_k),
                    Some((lo, hi)) => (
                        if cross(lo, lo_k) > 0.0 { lo_k } else { lo },
                        if cross(hi_k, hi) > 0.0 { hi_k } else { hi },
                    ),
                });
                reach2 = reach2.max(r2);
                end = k;
                k += 1;
                continue;
            }
        } else if !(end > anchor && end + 1 < run.len()) {
            break;
        }
        // The segment ends at the last point inside (a point outside the cone or nearer than
        // one inside it, or the run's end with points after the last inside); the points
        // after it start a segment of their own.
        anchor = end;
        out.push(run[anchor]);
        cone = None;
        reach2 = 0.0;
        k = anchor + 1;
    }
    if anchor + 1 < run.len() {
        out.push(run[run.len() - 1]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interactive::Session;
    use crate::scenario::Scenario;

    /// A sample of the paper scenario, its time and Z replaced.
    fn samples(values: &[f64]) -> Vec<crate::run::Sample> {
        let mut session = Session::new(Scenario::paper());
        for _ in 0..40 {
            session.step_once();
        }
        let one = *session
            .focused()
            .history
            .samples
            .back()
            .expect("a sample every 20 ms");
        values
            .iter()
            .enumerate()
            .map(|(i, v)| {
                let mut s = one;
                s.time_s = i as f64 * 0.02;
                s.q[2] = *v;
                s
            })
            .collect()
    }

    #[test]
    fn the_envelope_keeps_each_runs_extremes_in_time_order_and_the_last_sample() {
        // A spike in one sample of 1500 survives the thinning.
        let mut values: Vec<f64> = (0..1500).map(|i| (i as f64 * 0.01).sin()).collect();
        values[777] = 9.0;
        let s = samples(&values);
        let bucket = envelope_bucket(s.len(), 700.0);
        assert_eq!(bucket, 5);
        let e = envelope(&s, |x| x.q[2], bucket);
        assert!(e.len() <= 2 * 1500 / bucket + 1, "{} points", e.len());
        assert!(e.iter().any(|p| p[1] == 9.0), "the spike is kept");
        assert!(e.windows(2).all(|w| w[0][0] < w[1][0]), "time increases");
        assert_eq!(e.last().unwrap()[0], s.last().unwrap().time_s);
        let (lo, hi) = values
            .iter()
            .fold((f64::MAX, f64::MIN), |(l, h), v| (l.min(*v), h.max(*v)));
        let (elo, ehi) = e
            .iter()
            .fold((f64::MAX, f64::MIN), |(l, h), p| (l.min(p[1]), h.max(p[1])));
        assert_eq!((elo, ehi), (lo, hi));
        // Each run's lowest and highest, every run.
        for (run, i) in s.chunks(bucket).zip(0..) {
            let v: Vec<f64> = run.iter().map(|x| x.q[2]).collect();
            let (l, h) = v
                .iter()
                .fold((f64::MAX, f64::MIN), |(l, h), x| (l.min(*x), h.max(*x)));
            let t0 = run[0].time_s;
            let t1 = run[run.len() - 1].time_s;
            let inside: Vec<f64> = e
                .iter()
                .filter(|p| p[0] >= t0 && p[0] <= t1)
                .map(|p| p[1])
                .collect();
            assert!(inside.contains(&l) && inside.contains(&h), "run {i}");
        }
        // A flat run: its first and last sample (the first lowest, the last highest).
        let ten = samples(&[1.0; 10]);
        let flat = envelope(&ten, |x| x.q[2], 5);
        assert_eq!(
            flat.iter().map(|p| p[0]).collect::<Vec<_>>(),
            [0, 4, 5, 9].map(|i| ten[i].time_s)
        );
        // Few samples: every one.
        let few = samples(&values[..300]);
        assert_eq!(
            envelope(&few, |x| x.q[2], envelope_bucket(300, 700.0)).len(),
            300
        );
        // A gap (NaN: no desired value) stays a gap.
        let mut gap = values.clone();
        gap[40] = f64::NAN;
        let e = envelope(&samples(&gap), |x| x.q[2], 5);
        assert!(e.iter().any(|p| p[1].is_nan()));
    }

    /// The distance from `p` to the segment `a`-`b`, after scaling.
    fn distance(p: [f64; 2], a: [f64; 2], b: [f64; 2], scale: [f64; 2]) -> f64 {
        let s = |q: [f64; 2]| [q[0] * scale[0], q[1] * scale[1]];
        let (p, a, b) = (s(p), s(a), s(b));
        let ab = [b[0] - a[0], b[1] - a[1]];
        let ap = [p[0] - a[0], p[1] - a[1]];
        let len2 = ab[0] * ab[0] + ab[1] * ab[1];
        let t = if len2 > 0.0 {
            ((ap[0] * ab[0] + ap[1] * ab[1]) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (ap[0] - t * ab[0]).hypot(ap[1] - t * ab[1])
    }

    /// Every input point lies within the tolerance of the simplified line's segment over its
    /// x (brute force), and the simplified line is a subset with the same ends.
    fn check(points: &[[f64; 2]], scale: [f64; 2], tolerance: f64) -> Vec<[f64; 2]> {
        let out = simplify(points, scale, tolerance);
        assert_eq!(out.first(), points.first());
        assert_eq!(out.last(), points.last());
        assert!(out.iter().all(|q| points.contains(q)), "a subset");
        for p in points {
            let near = out
                .windows(2)
                .filter(|w| w[0][0] <= p[0] && p[0] <= w[1][0])
                .map(|w| distance(*p, w[0], w[1], scale))
                .fold(f64::INFINITY, f64::min);
            assert!(
                near <= tolerance * (1.0 + 1e-9),
                "{p:?} is {near} from the line"
            );
        }
        out
    }

    #[test]
    fn a_simplified_line_passes_within_the_tolerance_of_every_point() {
        let scale = [700.0 / 30.0, 300.0 / 2.0];
        // A smooth curve: a few points are enough.
        let smooth: Vec<[f64; 2]> = (0..1400)
            .map(|i| {
                let t = i as f64 * 30.0 / 1400.0;
                [t, (t * 0.4).sin() + 0.2 * (t * 1.3).cos()]
            })
            .collect();
        let out = check(&smooth, scale, TOLERANCE_PT);
        assert!(out.len() < 100, "{} points of 1400", out.len());
        // A straight line: its two ends.
        let line: Vec<[f64; 2]> = (0..500).map(|i| [i as f64, 2.0 * i as f64]).collect();
        assert_eq!(check(&line, [1.0, 1.0], 0.1).len(), 2);
        // A random walk (noise is drawn as it is), with a spike and steps.
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        let mut value = 0.0;
        let walk: Vec<[f64; 2]> = (0..2000)
            .map(|i| {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                value += (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
                let spike = if i == 1234 { 40.0 } else { 0.0 };
                let step = if i > 1500 { 15.0 } else { 0.0 };
                [i as f64 * 0.01, value * 0.05 + spike + step]
            })
            .collect();
        for tolerance in [0.05, 0.2, 1.0, 5.0] {
            let out = check(&walk, [40.0, 10.0], tolerance);
            assert!(out.iter().any(|p| p[1] > 35.0), "the spike is kept");
        }
        // A spike just before the end, the last point back near the one before the spike.
        let late = [[0.0, 0.0], [1.0, 0.0], [1.01, 50.0], [1.02, 0.0]];
        assert_eq!(check(&late, [1.0, 1.0], 0.2).len(), 4);
        // Points repeated and back-and-forth in y within one x (an envelope's pairs).
        let zigzag: Vec<[f64; 2]> = (0..600)
            .map(|i| [(i / 2) as f64, if i % 2 == 0 { 0.0 } else { 3.0 }])
            .collect();
        check(&zigzag, [1.0, 1.0], 0.2);
    }

    #[test]
    fn gaps_are_kept_and_bad_scales_keep_every_point() {
        let mut points: Vec<[f64; 2]> = (0..300).map(|i| [i as f64, 1.0]).collect();
        points[100][1] = f64::NAN;
        let out = simplify(&points, [1.0, 1.0], 0.2);
        // Each finite run as its two ends, the gap between them.
        assert_eq!(out.len(), 5, "{out:?}");
        assert!(out[2][1].is_nan());
        assert_eq!(
            [out[0][0], out[1][0], out[3][0], out[4][0]],
            [0.0, 99.0, 101.0, 299.0]
        );
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert_eq!(simplify(&points, [bad, 1.0], 0.2).len(), 300);
            assert_eq!(simplify(&points, [1.0, 1.0], bad).len(), 300);
        }
        assert!(simplify(&[], [1.0, 1.0], 0.2).is_empty());
    }
}
