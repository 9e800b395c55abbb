//! Files: save and load the design as JSON, export the plotted results as
//! CSV; at a typed path natively, as downloads and a file picker in the
//! browser; a design JSON dropped onto the window opens in both.

use eframe::egui;

use num_complex::Complex64;

use super::canvas;
use super::theme::Palette;
use super::{Command, RingwingApp};
use crate::analysis::StartUp as _;
#[cfg(not(target_arch = "wasm32"))]
use crate::design::Design;
use crate::render::{self, Scene};
use crate::report::csv;

/// The largest design file opened, bytes (a design JSON is a few kB).
pub const MAX_DESIGN_FILE_BYTES: usize = 1_000_000;

/// Opens the first design JSON dropped onto the window this frame:
/// natively by [`load`] from its path (which Save and Load then use); in
/// the browser read asynchronously and opened when it arrives, as a picked
/// file is. A file that is not a design says why and the design is kept.
pub fn open_dropped(app: &mut RingwingApp, ctx: &egui::Context) {
    let Some(file) = ctx.input(|i| i.raw.dropped_files.first().cloned()) else {
        return;
    };
    #[cfg(target_arch = "wasm32")]
    {
        app.message = super::web::read_dropped(app, file).err();
    }
    // Natively: the dropped file's path becomes the typed one, and Load
    // opens it as it opens a typed path.
    #[cfg(not(target_arch = "wasm32"))]
    match file.path().to_str() {
        Some(path) => {
            path.clone_into(&mut app.saved.path);
            app.commands.push(Command::Load);
        }
        None => {
            app.message = Some(format!(
                "cannot open {}: its path is not UTF-8",
                file.path().display()
            ));
        }
    }
}

/// A design file's `bytes` as text: refused when over
/// [`MAX_DESIGN_FILE_BYTES`] or not UTF-8.
pub fn design_text(name: &str, bytes: Vec<u8>) -> Result<String, String> {
    if bytes.len() > MAX_DESIGN_FILE_BYTES {
        return Err(too_large(name, bytes.len() as f64));
    }
    String::from_utf8(bytes).map_err(|_| format!("{name} is not text: a design file is JSON"))
}

/// The refusal of a file of `bytes` over [`MAX_DESIGN_FILE_BYTES`].
pub fn too_large(name: &str, bytes: f64) -> String {
    format!(
        "{name} is {:.0} kB; a design file is at most {:.0} kB",
        bytes / 1e3,
        MAX_DESIGN_FILE_BYTES as f64 / 1e3
    )
}

/// While files are dragged over the window: a veil over it saying what a
/// drop does.
pub fn drop_hint(ctx: &egui::Context) {
    if ctx.input(|i| i.raw.hovered_files.is_empty()) {
        return;
    }
    let painter = ctx.layer_painter(egui::LayerId::new(
        egui::Order::Foreground,
        egui::Id::unique("drop hint"),
    ));
    let screen = ctx.content_rect();
    painter.rect_filled(screen, 0.0, egui::Color32::from_black_alpha(160));
    painter.text(
        screen.center(),
        egui::Align2::CENTER_CENTER,
        "drop a design JSON to open it",
        egui::FontId::proportional(22.0),
        egui::Color32::WHITE,
    );
}

/// The file controls: (natively) the path, then Save, Load and Export CSV,
/// which the frame's [`Command`]s carry to [`save`], [`load`] and
/// [`export_csv`].
pub fn files_ui(app: &mut RingwingApp, ui: &mut egui::Ui) {
    #[cfg(not(target_arch = "wasm32"))]
    {
        let label = ui.label("file");
        ui.add(egui::TextEdit::singleline(&mut app.saved.path).desired_width(140.0))
            .labelled_by(label.id)
            .on_hover_text("Path of the design JSON to save or load; CSV exports go beside it");
    }
    let (save, load, export) = if cfg!(target_arch = "wasm32") {
        (
            "Download the design as JSON (SI units)",
            ("Load…", "Open a design JSON from a file"),
            "Download the plotted frequency response and start-up transient as CSV",
        )
    } else {
        (
            "Save the design as JSON (SI units)",
            ("Load", "Load a design JSON"),
            "Write the plotted frequency response and start-up transient as CSV",
        )
    };
    for (name, label, tooltip, command) in [
        ("save", "Save", save, Command::Save),
        ("load", load.0, load.1, Command::Load),
        ("export csv", "Export CSV", export, Command::ExportCsv),
        (
            "export svg",
            "Export SVG",
            "The structure to scale as SVG, at rest and at the forced response's largest \
             amplitude, with its scale bar",
            Command::ExportSvg,
        ),
    ] {
        let button = ui.button(label).on_hover_text(tooltip);
        app.layout.controls.push((name, button.rect));
        if button.clicked() {
            app.commands.push(command);
        }
    }
}

/// Saves the design as JSON at the typed path, and says so; the message
/// says why not.
#[cfg(not(target_arch = "wasm32"))]
pub fn save(app: &mut RingwingApp) {
    let text = app.saved.design.to_json() + "\n";
    let path = app.saved.path.clone();
    match std::fs::write(&path, text) {
        Ok(()) => {
            app.message = None;
            app.notice = Some(format!("saved the design to {}", shown_path(&path)));
            app.saved_as(&path);
        }
        Err(e) => app.message = Some(format!("cannot write {path}: {e}")),
    }
}

/// `path` made absolute where it can be, so that a notice says where a
/// file went whatever folder the app was started in.
#[cfg(not(target_arch = "wasm32"))]
fn shown_path(path: &str) -> String {
    std::path::absolute(path).map_or_else(|_| path.to_owned(), |p| p.display().to_string())
}

/// Proposes the design JSON at the typed path; the message says why not
/// (a file over [`MAX_DESIGN_FILE_BYTES`] or not text is refused unread or
/// unparsed, as in the browser).
#[cfg(not(target_arch = "wasm32"))]
pub fn load(app: &mut RingwingApp) {
    let path = app.saved.path.clone();
    let size = std::fs::metadata(&path).map_or(0, |m| m.len());
    let opened = if size > MAX_DESIGN_FILE_BYTES as u64 {
        Err(too_large(&path, size as f64))
    } else {
        std::fs::read(&path)
            .map_err(|e| format!("cannot read {path}: {e}"))
            .and_then(|bytes| design_text(&path, bytes))
            .and_then(|text| Design::from_json(&text, &path).map_err(|e| e.to_string()))
    };
    match opened {
        Ok(design) => app.apply(Command::OpenFile {
            name: shown_path(&path),
            design,
        }),
        Err(e) => app.message = Some(e),
    }
}

/// The typed path without its `.json`: what exports are named after.
#[cfg(not(target_arch = "wasm32"))]
fn typed_stem(app: &RingwingApp) -> String {
    let path = &app.saved.path;
    path.strip_suffix(".json").unwrap_or(path).to_owned()
}

/// Writes the CSV files beside the typed path; the message says why not.
#[cfg(not(target_arch = "wasm32"))]
pub fn export_csv(app: &mut RingwingApp) {
    let stem = typed_stem(app);
    let mut written = Vec::new();
    app.message = csv_files(app).into_iter().find_map(|(name, text)| {
        let path = format!("{stem}.{name}.csv");
        match std::fs::write(&path, text) {
            Ok(()) => {
                written.push(shown_path(&path));
                None
            }
            Err(e) => Some(format!("cannot write {path}: {e}")),
        }
    });
    if app.message.is_none() {
        app.notice = Some(format!("exported {}", written.join(" and ")));
    }
}

/// Writes the canvas's picture as SVG beside the typed path; the message
/// says why not.
#[cfg(not(target_arch = "wasm32"))]
pub fn export_svg(app: &mut RingwingApp) {
    let Some(text) = picture(app) else {
        app.message = Some("nothing to export: the design has not been solved".to_owned());
        return;
    };
    let path = format!("{}.svg", typed_stem(app));
    match std::fs::write(&path, text) {
        Ok(()) => app.notice = Some(format!("exported {}", shown_path(&path))),
        Err(e) => app.message = Some(format!("cannot write {path}: {e}")),
    }
}

/// Downloads the canvas's picture as SVG; the message says why not.
#[cfg(target_arch = "wasm32")]
pub fn export_svg(app: &mut RingwingApp) {
    let Some(text) = picture(app) else {
        app.message = Some("nothing to export: the design has not been solved".to_owned());
        return;
    };
    let name = format!("{}.svg", stem(app));
    app.message = super::web::download(&name, &text, "image/svg+xml").err();
    if app.message.is_none() {
        app.notice = Some(format!("downloaded {name}"));
    }
}

/// The picture for a report: the structure to scale at rest (the ghost)
/// and at the instant of the forced response's largest displacement, in
/// the light theme's colours, with a scale bar; line widths as on the
/// canvas.
fn picture(app: &RingwingApp) -> Option<String> {
    let solved = app.jobs.solved.as_ref()?;
    let design = &app.saved.design;
    let mech = &solved.lin.mechanism;
    let rest = solved.lin.linear.system.rest();
    let palette = Palette::for_visuals(&egui::Visuals::light());
    let mut scene = Scene::default();
    canvas::structure(
        design,
        mech,
        rest,
        &palette,
        Some(palette.ghost),
        &mut scene,
    );
    let at = |k: usize| {
        let phase = 2.0 * std::f64::consts::PI * k as f64 / 72.0;
        let e = Complex64::new(phase.cos(), phase.sin());
        solved.forced.map(|z| (z * e).im)
    };
    let largest = (0..72)
        .map(at)
        .max_by(|a, b| a.amax().total_cmp(&b.amax()))?;
    canvas::structure(design, mech, &(rest + largest), &palette, None, &mut scene);
    let points_per_metre = app.layout.view.map_or(4000.0, |v| v.points_per_metre);
    Some(render::svg(
        &scene,
        points_per_metre,
        canvas::bar_length(points_per_metre),
        &design.name,
    ))
}

/// The stem of the browser's download names.
#[cfg(target_arch = "wasm32")]
fn stem(app: &RingwingApp) -> String {
    format!("ringwing-{}", app.saved.preset)
}

/// Downloads the design as JSON; the message says why not.
#[cfg(target_arch = "wasm32")]
pub fn save(app: &mut RingwingApp) {
    let text = app.saved.design.to_json() + "\n";
    let name = format!("{}.json", stem(app));
    app.message = super::web::download(&name, &text, "application/json").err();
    if app.message.is_none() {
        app.notice = Some(format!("downloaded the design as {name}"));
        app.saved_as(&name);
    }
}

/// Opens the file picker; the picked design is proposed when it arrives.
#[cfg(target_arch = "wasm32")]
pub fn load(app: &mut RingwingApp) {
    app.message = super::web::pick_design(app).err();
}

/// Downloads the CSV files; the message says why not.
#[cfg(target_arch = "wasm32")]
pub fn export_csv(app: &mut RingwingApp) {
    let stem = stem(app);
    let mut names = Vec::new();
    app.message = csv_files(app).into_iter().find_map(|(name, text)| {
        let file = format!("{stem}.{name}.csv");
        let failed = super::web::download(&file, &text, "text/csv").err();
        names.push(file);
        failed
    });
    if app.message.is_none() {
        app.notice = Some(format!("downloaded {}", names.join(" and ")));
    }
}

/// The plotted frequency response and start-up transient as CSV texts, each
/// with the name it is saved under: the columns the app plots, written by
/// the command line's CSV writer ([`csv::response::AMPLITUDES`],
/// [`csv::start_up::ROTATION`]).
fn csv_files(app: &RingwingApp) -> [(&'static str, String); 2] {
    let points = app
        .jobs
        .solved
        .as_ref()
        .map_or(&[][..], |s| &s.analysis.response.points[..]);
    let samples = app
        .jobs
        .start_up
        .as_ref()
        .map_or(&[][..], |job| job.run.samples());
    [
        (
            "frequency-response",
            csv::table(&csv::response::AMPLITUDES, points),
        ),
        ("start-up", csv::table(&csv::start_up::ROTATION, samples)),
    ]
}
