//! Figures (SVG, plotters): line and scatter charts, one 3D scatter.
//! File names carry the paper's figure number where the figure reproduces one.

use crate::error::{CliError, Result};
use plotters::prelude::*;
use std::path::Path;

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Solid line.
    Line,
    /// Dashed line.
    Dashed,
    /// Small dots.
    Dots,
    /// Large open circles (a few reference points, e.g. the paper's).
    Marker,
}

/// A named series, possibly broken into segments (gaps where undefined).
#[derive(Clone, Debug)]
pub struct Series {
    /// Legend label.
    pub label: String,
    /// Connected runs of points.
    pub segments: Vec<Vec<(f64, f64)>>,
    /// Drawing style.
    pub kind: Kind,
}

impl Series {
    /// Builds a series from `(x, Option<y>)` pairs; `None` breaks the line.
    pub fn from_opt<I: IntoIterator<Item = (f64, Option<f64>)>>(
        label: &str,
        kind: Kind,
        pts: I,
    ) -> Self {
        let mut segments = vec![Vec::new()];
        for (x, y) in pts {
            match y {
                Some(y) if y.is_finite() => {
                    segments.last_mut().map(|s| s.push((x, y))).unwrap_or(())
                }
                _ => {
                    if segments.last().is_some_and(|s| !s.is_empty()) {
                        segments.push(Vec::new());
                    }
                }
            }
        }
        segments.retain(|s| !s.is_empty());
        Series {
            label: label.to_string(),
            segments,
            kind,
        }
    }
    /// A series from points.
    pub fn new(label: &str, kind: Kind, pts: Vec<(f64, f64)>) -> Self {
        Series {
            label: label.to_string(),
            segments: vec![pts],
            kind,
        }
    }
}

/// A reference line across the chart.
#[derive(Clone, Debug)]
pub enum Ref {
    /// y = value.
    H(f64, String),
    /// x = value.
    V(f64, String),
}

const COLORS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
];

fn err(path: &Path) -> impl Fn(String) -> CliError + '_ {
    move |e| CliError::write(path, e)
}

fn bounds(series: &[Series], refs: &[Ref]) -> ((f64, f64), (f64, f64)) {
    let mut x = (f64::INFINITY, f64::NEG_INFINITY);
    let mut y = (f64::INFINITY, f64::NEG_INFINITY);
    for s in series {
        for seg in &s.segments {
            for &(a, b) in seg {
                x = (x.0.min(a), x.1.max(a));
                y = (y.0.min(b), y.1.max(b));
            }
        }
    }
    for r in refs {
        match r {
            Ref::H(v, _) => y = (y.0.min(*v), y.1.max(*v)),
            Ref::V(v, _) => x = (x.0.min(*v), x.1.max(*v)),
        }
    }
    let pad = |(lo, hi): (f64, f64)| {
        if !lo.is_finite() || !hi.is_finite() {
            return (0.0, 1.0);
        }
        let span = (hi - lo).abs().max(1e-9);
        (lo - 0.05 * span, hi + 0.05 * span)
    };
    (pad(x), pad(y))
}

/// Draws a 2D chart of line/dot series with reference lines to an SVG file.
pub fn chart(
    path: &Path,
    title: &str,
    xlabel: &str,
    ylabel: &str,
    series: &[Series],
    refs: &[Ref],
) -> Result<()> {
    draw(
        path,
        title,
        (xlabel, ylabel),
        series,
        refs,
        bounds(series, refs),
        false,
    )
}

/// A plan view: the same as [`chart`] with one metre on x as long as one on
/// y (a circle looks round).
pub fn plan_chart(
    path: &Path,
    title: &str,
    xlabel: &str,
    ylabel: &str,
    series: &[Series],
) -> Result<()> {
    let ((x0, x1), (y0, y1)) = bounds(series, &[]);
    // The plotting area is about 764 x 450 px (860 x 560 less margins, the
    // label areas and the caption).
    let aspect = 764.0 / 450.0;
    let (w, h) = (x1 - x0, y1 - y0);
    let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    let (w, h) = if w / h < aspect {
        (h * aspect, h)
    } else {
        (w, w / aspect)
    };
    let b = ((cx - 0.5 * w, cx + 0.5 * w), (cy - 0.5 * h, cy + 0.5 * h));
    draw(path, title, (xlabel, ylabel), series, &[], b, true)
}

type Bounds = ((f64, f64), (f64, f64));

/// A point of the legend's swatch, px.
type Px = (i32, i32);

/// The plotting area, px (860 x 560 less the margins, label areas and
/// caption).
const AREA_PX: (f64, f64) = (764.0, 450.0);

/// The legend's size, px, for these labels.
fn legend_px(labels: &[&str]) -> (f64, f64) {
    let longest = labels.iter().map(|l| l.chars().count()).max().unwrap_or(0);
    (
        7.5 * longest as f64 + 48.0,
        19.0 * labels.len() as f64 + 14.0,
    )
}

/// Where the legend goes so that it covers no data: the first empty corner
/// (upper left, upper right, lower right, lower left); if every corner holds
/// data, the y range (and x too, for a plan view, to keep its scale) grows
/// until the upper left one is empty. Returns the corner and the bounds.
fn place_legend(
    series: &[Series],
    labels: &[&str],
    b: Bounds,
    equal: bool,
) -> (SeriesLabelPosition, Bounds) {
    let ((x0, x1), (y0, y1)) = b;
    if labels.is_empty() {
        return (SeriesLabelPosition::UpperLeft, b);
    }
    let (w, h) = legend_px(labels);
    let fw = ((w + 12.0) / AREA_PX.0).min(0.9);
    let fh = ((h + 12.0) / AREA_PX.1).min(0.9);
    let (dx, dy) = (fw * (x1 - x0), fh * (y1 - y0));
    let corners = [
        (SeriesLabelPosition::UpperLeft, (x0, x0 + dx), (y1 - dy, y1)),
        (
            SeriesLabelPosition::UpperRight,
            (x1 - dx, x1),
            (y1 - dy, y1),
        ),
        (
            SeriesLabelPosition::LowerRight,
            (x1 - dx, x1),
            (y0, y0 + dy),
        ),
        (SeriesLabelPosition::LowerLeft, (x0, x0 + dx), (y0, y0 + dy)),
    ];
    let inside = |(xa, xb): (f64, f64), (ya, yb): (f64, f64)| {
        series
            .iter()
            .flat_map(|s| s.segments.iter().flatten())
            .any(|&(x, y)| x >= xa && x <= xb && y >= ya && y <= yb)
            || series.iter().any(|s| {
                // A line crossing the corner between two points outside it.
                matches!(s.kind, Kind::Line | Kind::Dashed)
                    && s.segments.iter().any(|seg| {
                        seg.windows(2).any(|p| {
                            (0..=8).any(|k| {
                                let t = k as f64 / 8.0;
                                let x = p[0].0 + t * (p[1].0 - p[0].0);
                                let y = p[0].1 + t * (p[1].1 - p[0].1);
                                x >= xa && x <= xb && y >= ya && y <= yb
                            })
                        })
                    })
            })
    };
    for (pos, xs, ys) in corners {
        if !inside(xs, ys) {
            return (pos, b);
        }
    }
    let k = 1.0 / (1.0 - fh);
    let y1n = y0 + (y1 - y0) * k;
    let x1n = if equal { x0 + (x1 - x0) * k } else { x1 };
    (SeriesLabelPosition::UpperLeft, ((x0, x1n), (y0, y1n)))
}

/// The series with a note on each that coincides with an earlier one (all
/// its points within a thousandth of the chart's span), so that a legend
/// entry whose curve is hidden under another says so.
fn note_coincident(series: &[Series], b: Bounds) -> Vec<Series> {
    let ((x0, x1), (y0, y1)) = b;
    let (tx, ty) = (1e-3 * (x1 - x0).abs(), 1e-3 * (y1 - y0).abs());
    let same = |a: &Series, c: &Series| {
        a.segments.len() == c.segments.len()
            && a.segments.iter().zip(&c.segments).all(|(p, q)| {
                p.len() == q.len()
                    && p.iter()
                        .zip(q)
                        .all(|(u, v)| (u.0 - v.0).abs() <= tx && (u.1 - v.1).abs() <= ty)
            })
    };
    let mut out: Vec<Series> = series.to_vec();
    for k in 1..series.len() {
        if series[k].label.is_empty() || series[k].segments.iter().all(|s| s.is_empty()) {
            continue;
        }
        if let Some(j) =
            (0..k).find(|&j| !series[j].label.is_empty() && same(&series[j], &series[k]))
        {
            out[k].label = format!("{} (coincides with {})", series[k].label, series[j].label);
        }
    }
    out
}

#[allow(clippy::too_many_arguments)]
/// An axis tick as plotters prints an f64 by default (its pretty
/// printer, up to five decimals), without the minus sign of a tick that
/// rounds to zero ("-0.0").
fn axis_tick(v: &f64) -> String {
    let s = plotters::data::float::FloatPrettyPrinter {
        allow_scientific: false,
        min_decimal: 1,
        max_decimal: 5,
    }
    .print(*v);
    match s.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => s,
    }
}

fn draw(
    path: &Path,
    title: &str,
    (xlabel, ylabel): (&str, &str),
    series: &[Series],
    refs: &[Ref],
    bounds: Bounds,
    equal: bool,
) -> Result<()> {
    let series = &note_coincident(series, bounds);
    let labels: Vec<&str> = series
        .iter()
        .map(|s| s.label.as_str())
        .chain(refs.iter().map(|r| match r {
            Ref::H(_, l) | Ref::V(_, l) => l.as_str(),
        }))
        .filter(|l| !l.is_empty())
        .collect();
    let (corner, ((x0, x1), (y0, y1))) = place_legend(series, &labels, bounds, equal);
    let e = err(path);
    crate::output::record(path);
    let root = SVGBackend::new(path, (860, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| e(x.to_string()))?;
    let mut ch = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(64)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|x| e(x.to_string()))?;
    ch.configure_mesh()
        .x_desc(xlabel)
        .y_desc(ylabel)
        .x_label_formatter(&axis_tick)
        .y_label_formatter(&axis_tick)
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(|x| e(x.to_string()))?;
    for (k, s) in series.iter().enumerate() {
        let c = COLORS[k % COLORS.len()];
        let mut first = true;
        for seg in &s.segments {
            let anno = match s.kind {
                Kind::Line => ch
                    .draw_series(LineSeries::new(seg.iter().copied(), c.stroke_width(2)))
                    .map_err(|x| e(x.to_string()))?,
                Kind::Dashed => ch
                    .draw_series(DashedLineSeries::new(
                        seg.iter().copied(),
                        6,
                        4,
                        c.stroke_width(2),
                    ))
                    .map_err(|x| e(x.to_string()))?,
                Kind::Dots => ch
                    .draw_series(seg.iter().map(|p| Circle::new(*p, 1, c.filled())))
                    .map_err(|x| e(x.to_string()))?,
                Kind::Marker => ch
                    .draw_series(seg.iter().map(|p| Circle::new(*p, 6, c.stroke_width(2))))
                    .map_err(|x| e(x.to_string()))?,
            };
            if first && !s.label.is_empty() {
                // The swatch is drawn the way the series is.
                let kind = s.kind;
                anno.label(s.label.clone()).legend(move |(x, y)| {
                    let (a, b, r): (Vec<Px>, Vec<Px>, i32) = match kind {
                        Kind::Line => (vec![(0, 0), (18, 0)], vec![], 0),
                        Kind::Dashed => (vec![(0, 0), (6, 0)], vec![(11, 0), (17, 0)], 0),
                        Kind::Dots => (vec![(3, 0), (5, 0)], vec![(12, 0), (14, 0)], 0),
                        Kind::Marker => (vec![], vec![], 5),
                    };
                    let w = if kind == Kind::Dots { 4 } else { 2 };
                    let ring = c.mix(if r > 0 { 1.0 } else { 0.0 }).stroke_width(2);
                    EmptyElement::at((x, y))
                        + PathElement::new(a, c.stroke_width(w))
                        + PathElement::new(b, c.stroke_width(w))
                        + Circle::new((9, 0), r, ring)
                });
                first = false;
            }
        }
    }
    let grey = RGBColor(90, 90, 90);
    for r in refs {
        let (pts, label) = match r {
            Ref::H(v, l) => (vec![(x0, *v), (x1, *v)], l),
            Ref::V(v, l) => (vec![(*v, y0), (*v, y1)], l),
        };
        let anno = ch
            .draw_series(DashedLineSeries::new(pts, 3, 3, grey.stroke_width(1)))
            .map_err(|x| e(x.to_string()))?;
        if !label.is_empty() {
            anno.label(label.clone())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], grey));
        }
    }
    ch.configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(corner)
        .draw()
        .map_err(|x| e(x.to_string()))?;
    root.present().map_err(|x| e(x.to_string()))?;
    Ok(())
}

/// A labelled group of 3D points.
pub type PointGroup = (String, Vec<(f64, f64, f64)>);

/// Draws a 3D scatter of labelled point groups to an SVG file.
pub fn scatter3d(path: &Path, title: &str, labels: [&str; 3], groups: &[PointGroup]) -> Result<()> {
    let e = err(path);
    crate::output::record(path);
    let root = SVGBackend::new(path, (860, 700)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| e(x.to_string()))?;
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for (_, g) in groups {
        for p in g {
            for (k, v) in [p.0, p.1, p.2].into_iter().enumerate() {
                lo[k] = lo[k].min(v);
                hi[k] = hi[k].max(v);
            }
        }
    }
    for k in 0..3 {
        if !lo[k].is_finite() {
            lo[k] = 0.0;
            hi[k] = 1.0;
        }
        // Wide enough that the end ticks of two axes do not meet in a corner.
        let pad = 0.12 * (hi[k] - lo[k]).max(1e-9);
        lo[k] -= pad;
        hi[k] += pad;
    }
    let mut ch = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(16)
        .build_cartesian_3d(lo[0]..hi[0], lo[1]..hi[1], lo[2]..hi[2])
        .map_err(|x| e(x.to_string()))?;
    ch.with_projection(|mut p| {
        p.yaw = 0.6;
        p.pitch = 0.35;
        p.scale = 0.85;
        p.into_matrix()
    });
    ch.configure_axes()
        .light_grid_style(RGBColor(230, 230, 230))
        .max_light_lines(3)
        .x_labels(5)
        .y_labels(6)
        .z_labels(5)
        .x_formatter(&|v| format!("{v:.0}"))
        .y_formatter(&|v| format!("{v:.0}"))
        .z_formatter(&|v| format!("{v:.0}"))
        .draw()
        .map_err(|x| e(x.to_string()))?;
    // Each axis named beside it (plotters' 3D axes carry no titles).
    let mid = |k: usize| 0.5 * (lo[k] + hi[k]);
    let style = ("sans-serif", 15).into_font().color(&BLACK);
    for (text, at) in [
        (labels[0], (mid(0), lo[1], hi[2] + 0.25 * (hi[2] - lo[2]))),
        (labels[1], (lo[0], hi[1] + 0.06 * (hi[1] - lo[1]), hi[2])),
        (labels[2], (hi[0] + 0.2 * (hi[0] - lo[0]), lo[1], mid(2))),
    ] {
        ch.draw_series(std::iter::once(Text::new(
            text.to_string(),
            at,
            style.clone(),
        )))
        .map_err(|x| e(x.to_string()))?;
    }
    for (k, (label, g)) in groups.iter().enumerate() {
        let c = COLORS[k % COLORS.len()];
        ch.draw_series(
            g.iter()
                .map(|&(x, y, z)| Circle::new((x, y, z), 1, c.filled())),
        )
        .map_err(|x| e(x.to_string()))?
        .label(label.clone())
        .legend(move |(x, y)| Circle::new((x + 8, y), 4, c.filled()));
    }
    ch.configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(|x| e(x.to_string()))?;
    root.present().map_err(|x| e(x.to_string()))?;
    Ok(())
}

/// The design synthesis's Pareto front (`hugmb design optimize`, the
/// report): symmetric beta reach against the peak static servo torque.
pub fn pareto(path: &Path, front: &[hugmb_design::optimize::Candidate]) -> Result<()> {
    let pts: Vec<(f64, f64)> = front
        .iter()
        .map(|c| ((-c.beta_min_deg).min(c.beta_max_deg), c.peak_torque_Nm))
        .collect();
    chart(
        path,
        "Pareto front of the bow mechanism: symmetric beta reach against peak static servo torque",
        "symmetric beta reach (deg)",
        "peak static servo torque (N m)",
        &[Series::new("non-dominated designs", Kind::Marker, pts)],
        &[],
    )
}

/// The Pareto front in its three objectives: reach, torque and size.
pub fn pareto3d(path: &Path, front: &[hugmb_design::optimize::Candidate]) -> Result<()> {
    let pts: Vec<(f64, f64, f64)> = front
        .iter()
        .map(|c| {
            (
                (-c.beta_min_deg).min(c.beta_max_deg),
                c.peak_torque_Nm,
                c.size_mm,
            )
        })
        .collect();
    scatter3d(
        path,
        "Pareto front: symmetric beta reach, peak servo torque and the linkage's size",
        [
            "beta reach (deg)",
            "peak torque (N m)",
            "size: sum of lengths (mm)",
        ],
        &[("non-dominated designs".to_string(), pts)],
    )
}

/// A scalar field sampled on a grid (row 0 at the top), drawn as a colour
/// map with a colour bar: a diverging blue-white-red scale from `lo` to `hi`
/// (values beyond are clipped), `None` samples (inside the body) grey. Runs
/// of equal colour along a row are merged into one rectangle.
pub fn field_map(
    path: &Path,
    title: &str,
    (xlabel, ylabel): (&str, &str),
    grid: &hugmb_cfd::field::Grid,
    scale: f64,
    (lo, hi, bar_label): (f64, f64, &str),
) -> Result<()> {
    const LEVELS: usize = 24;
    let level = |v: f64| -> usize {
        let f = ((v - lo) / (hi - lo)).clamp(0.0, 1.0);
        ((f * LEVELS as f64) as usize).min(LEVELS - 1)
    };
    let colour = |k: usize| -> RGBColor {
        // Blue (0) through white (middle) to red (last).
        let f = (k as f64 + 0.5) / LEVELS as f64;
        let (a, b) = if f < 0.5 {
            ((59.0, 76.0, 192.0), (247.0, 247.0, 247.0))
        } else {
            ((247.0, 247.0, 247.0), (180.0, 4.0, 38.0))
        };
        let t = if f < 0.5 { f / 0.5 } else { (f - 0.5) / 0.5 };
        let m = |u: f64, v: f64| (u + (v - u) * t).round() as u8;
        RGBColor(m(a.0, b.0), m(a.1, b.1), m(a.2, b.2))
    };
    let e = err(path);
    crate::output::record(path);
    let [x0, x1, y0, y1] = grid.window.map(|v| v / scale);
    let aspect = (y1 - y0) / (x1 - x0);
    let w = 900u32;
    let h = ((w as f64 - 190.0) * aspect + 110.0).round() as u32;
    let root = SVGBackend::new(path, (w, h)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| e(x.to_string()))?;
    let (main, bar) = root.split_horizontally(w - 110);
    let mut ch = ChartBuilder::on(&main)
        .caption(title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(56)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|x| e(x.to_string()))?;
    let tick = |v: &f64| {
        let s = format!("{v:.1}");
        if s == "-0.0" { "0.0".into() } else { s }
    };
    ch.configure_mesh()
        .disable_mesh()
        .x_desc(xlabel)
        .y_desc(ylabel)
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .label_style(("sans-serif", 13))
        .draw()
        .map_err(|x| e(x.to_string()))?;
    let (dx, dy) = ((x1 - x0) / grid.nx as f64, (y1 - y0) / grid.ny as f64);
    let mut rects = Vec::new();
    for j in 0..grid.ny {
        let top = y1 - j as f64 * dy;
        let mut i = 0;
        while i < grid.nx {
            let key = grid.values[j * grid.nx + i].map(level);
            let mut k = i + 1;
            while k < grid.nx && grid.values[j * grid.nx + k].map(level) == key {
                k += 1;
            }
            let c = key.map_or(RGBColor(160, 160, 160), colour);
            rects.push(Rectangle::new(
                [(x0 + i as f64 * dx, top), (x0 + k as f64 * dx, top - dy)],
                c.filled(),
            ));
            i = k;
        }
    }
    ch.draw_series(rects).map_err(|x| e(x.to_string()))?;
    let mut cb = ChartBuilder::on(&bar)
        .margin_top(40)
        .margin_bottom(52)
        .margin_right(8)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..1.0, lo..hi)
        .map_err(|x| e(x.to_string()))?;
    cb.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc(bar_label)
        .y_label_formatter(&tick)
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 15))
        .draw()
        .map_err(|x| e(x.to_string()))?;
    let step = (hi - lo) / LEVELS as f64;
    cb.draw_series((0..LEVELS).map(|k| {
        let a = lo + k as f64 * step;
        Rectangle::new([(0.0, a), (1.0, a + step)], colour(k).filled())
    }))
    .map_err(|x| e(x.to_string()))?;
    root.present().map_err(|x| e(x.to_string()))?;
    Ok(())
}

#[cfg(test)]
mod tick_tests {
    #[test]
    fn a_tick_that_rounds_to_zero_has_no_sign() {
        assert_eq!(super::axis_tick(&-1e-17), "0.0");
        assert_eq!(super::axis_tick(&-0.05), "-0.05");
        assert_eq!(super::axis_tick(&0.15), "0.15");
        assert_eq!(super::axis_tick(&-2.0), "-2.0");
    }
}
