//! A [`Scene`] as an SVG document, to scale in millimetres, for reports.

use std::fmt::Write as _;

use eframe::egui::Color32;

use super::Scene;

/// `scene` as an SVG document: world metres drawn as millimetres (the
/// document's unit, y up as on the canvas), line widths and disc radii as
/// they look on a canvas of `points_per_metre`, a scale bar of
/// `scale_bar_m` (m) at the lower left, and `title` as the document's title.
pub fn svg(scene: &Scene, points_per_metre: f64, scale_bar_m: f64, title: &str) -> String {
    let mm_per_point = 1e3 / points_per_metre.max(f64::MIN_POSITIVE);
    let points = scene
        .segments
        .iter()
        .flat_map(|s| [s.a, s.b])
        .chain(scene.discs.iter().map(|d| d.centre));
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in points {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k] * 1e3);
            hi[k] = hi[k].max(p[k] * 1e3);
        }
    }
    if !(lo[0].is_finite() && hi[0].is_finite()) {
        (lo, hi) = ([0.0; 2], [1.0; 2]);
    }
    let margin = 0.08 * (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1.0);
    let bar = scale_bar_m * 1e3;
    // Room below the structure for the scale bar and its label.
    let foot = 3.0 * margin;
    let (x0, y0) = (lo[0] - margin, -hi[1] - margin);
    let (w, h) = (
        hi[0] - lo[0] + 2.0 * margin,
        hi[1] - lo[1] + 2.0 * margin + foot,
    );
    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w:.3}mm" height="{h:.3}mm" viewBox="{x0:.3} {y0:.3} {w:.3} {h:.3}">"#
    );
    let _ = writeln!(out, "<title>{}</title>", escape(title));
    let _ = writeln!(out, r#"<g stroke-linecap="round" transform="scale(1,-1)">"#);
    for s in &scene.segments {
        let _ = writeln!(
            out,
            r#"<line x1="{:.4}" y1="{:.4}" x2="{:.4}" y2="{:.4}" stroke-width="{:.4}" {}/>"#,
            s.a[0] * 1e3,
            s.a[1] * 1e3,
            s.b[0] * 1e3,
            s.b[1] * 1e3,
            f64::from(s.width) * mm_per_point,
            paint("stroke", s.color)
        );
    }
    for d in &scene.discs {
        let _ = writeln!(
            out,
            r#"<circle cx="{:.4}" cy="{:.4}" r="{:.4}" {}/>"#,
            d.centre[0] * 1e3,
            d.centre[1] * 1e3,
            f64::from(d.radius) * mm_per_point,
            paint("fill", d.color)
        );
    }
    out.push_str("</g>\n");
    let (bx, by) = (lo[0], -lo[1] + 2.0 * margin);
    let _ = writeln!(
        out,
        r#"<g stroke="black" stroke-width="{:.4}" fill="none"><path d="M{bx:.4} {:.4} V{by:.4} H{:.4} V{:.4}"/></g>"#,
        0.4 * margin / 3.0,
        by - 0.3 * margin,
        bx + bar,
        by - 0.3 * margin
    );
    let _ = writeln!(
        out,
        r#"<text x="{:.4}" y="{:.4}" font-family="sans-serif" font-size="{:.4}" text-anchor="middle">{} mm</text>"#,
        bx + 0.5 * bar,
        by + 0.9 * margin,
        0.8 * margin,
        trim(bar)
    );
    out.push_str("</svg>\n");
    out
}

/// An SVG paint attribute pair (`stroke` or `fill` with its opacity) for
/// `color`.
fn paint(what: &str, color: Color32) -> String {
    let [r, g, b, a] = color.to_srgba_unmultiplied();
    format!(
        r#"{what}="rgb({r},{g},{b})" {what}-opacity="{:.3}""#,
        f32::from(a) / 255.0
    )
}

/// A length in mm without trailing zeros.
fn trim(mm: f64) -> String {
    let text = format!("{mm:.3}");
    text.trim_end_matches('0').trim_end_matches('.').to_owned()
}

/// `text` with XML's special characters escaped.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::{Disc, Segment};

    #[test]
    fn a_segment_and_a_disc_in_millimetres() {
        let scene = Scene {
            segments: vec![Segment {
                a: [0.0, 0.0],
                b: [0.01, 0.005],
                width: 2.0,
                color: Color32::from_rgb(10, 20, 30),
            }],
            discs: vec![Disc {
                centre: [0.01, 0.005],
                radius: 4.0,
                color: Color32::RED,
            }],
        };
        // 4000 points per metre: 0.25 mm per point.
        let text = svg(&scene, 4000.0, 0.005, "a <test>");
        assert!(text.starts_with("<svg "), "{text}");
        assert!(
            text.contains(r#"x2="10.0000" y2="5.0000" stroke-width="0.5000""#),
            "{text}"
        );
        assert!(text.contains(r#"r="1.0000""#), "{text}");
        assert!(text.contains(r#"stroke="rgb(10,20,30)""#), "{text}");
        assert!(text.contains("<title>a &lt;test&gt;</title>"), "{text}");
        assert!(text.contains(">5 mm</text>"), "{text}");
        assert!(text.trim_end().ends_with("</svg>"));
    }
}
