//! Colours and sizes of the canvas, in one place.

use eframe::egui::{Color32, Visuals};

/// Canvas colours for the current light or dark visuals.
#[derive(Debug, Clone, Copy)]
pub struct Palette {
    /// Canvas background.
    pub background: Color32,
    /// Undeformed geometry.
    pub ghost: Color32,
    /// A pinned reference design, drawn under the current one.
    pub reference: Color32,
    /// Wings.
    pub wing: Color32,
    /// Struts.
    pub strut: Color32,
    /// The actuator across the diameter.
    pub actuator: Color32,
    /// Handles.
    pub handle: Color32,
    /// A handle being dragged.
    pub handle_active: Color32,
    /// A refused position.
    pub refused: Color32,
    /// Scale bar and labels.
    pub ink: Color32,
}

impl Palette {
    /// The palette for `visuals`.
    pub fn for_visuals(visuals: &Visuals) -> Palette {
        if visuals.dark_mode {
            Palette {
                background: Color32::from_rgb(24, 26, 30),
                ghost: Color32::from_rgba_unmultiplied(160, 160, 170, 70),
                reference: Color32::from_rgba_unmultiplied(200, 120, 255, 150),
                wing: Color32::from_rgb(110, 190, 240),
                strut: Color32::from_rgb(200, 200, 200),
                actuator: Color32::from_rgb(120, 120, 130),
                handle: Color32::from_rgb(250, 200, 60),
                handle_active: Color32::from_rgb(255, 120, 40),
                refused: Color32::from_rgb(240, 70, 70),
                ink: Color32::from_rgb(220, 220, 220),
            }
        } else {
            Palette {
                background: Color32::from_rgb(248, 248, 246),
                ghost: Color32::from_rgba_unmultiplied(90, 90, 100, 60),
                reference: Color32::from_rgba_unmultiplied(140, 60, 200, 150),
                wing: Color32::from_rgb(30, 110, 190),
                strut: Color32::from_rgb(70, 70, 70),
                actuator: Color32::from_rgb(150, 150, 160),
                handle: Color32::from_rgb(210, 140, 0),
                handle_active: Color32::from_rgb(230, 80, 0),
                refused: Color32::from_rgb(200, 30, 30),
                ink: Color32::from_rgb(30, 30, 30),
            }
        }
    }
}

/// Bending stress as a fraction of the allowed stress, coloured from green
/// (unstressed) through yellow to red (at or above the limit).
pub fn stress_color(ratio: f64) -> Color32 {
    let r = ratio.clamp(0.0, 1.0) as f32;
    let (red, green) = if r < 0.5 {
        (2.0 * r, 1.0)
    } else {
        (1.0, 2.0 * (1.0 - r))
    };
    Color32::from_rgb((40.0 + 215.0 * red) as u8, (60.0 + 160.0 * green) as u8, 50)
}

/// Width of the ring and hinges on screen, points.
pub const RING_WIDTH: f32 = 3.0;
/// Width of wings on screen, points.
pub const WING_WIDTH: f32 = 3.0;
/// Width of struts on screen, points.
pub const STRUT_WIDTH: f32 = 2.0;
/// Radius of a hinge disc, points.
pub const HINGE_RADIUS: f32 = 4.0;
/// Radius of a handle, points.
pub const HANDLE_RADIUS: f32 = 6.0;
