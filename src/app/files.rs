//! Files: save and load the design as JSON, export the plotted results as
//! CSV; at a typed path natively, as downloads and a file picker in the
//! browser; a design JSON dropped onto the window opens in both.

use eframe::egui;

use num_complex::Complex64;

#[cfg(not(target_arch = "wasm32"))]
use std::sync::{Arc, Mutex};

use super::canvas;
use super::command::Purpose;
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

/// The file controls, which the frame's [`Command`]s carry out. Natively a
/// File menu: Open…, Save, Save As…, the recent files, the typed path with
/// its Load, and the exports, each through a file dialog. In the browser,
/// buttons: downloads and the file picker.
#[cfg(not(target_arch = "wasm32"))]
pub fn files_ui(app: &mut RingwingApp, ui: &mut egui::Ui) {
    let menu = ui
        .menu_button("File", |ui| file_menu(app, ui))
        .response
        .on_hover_text("Open, save and export the design");
    app.layout.controls.push(("file menu", menu.rect));
}

/// The File menu's entries (natively).
#[cfg(not(target_arch = "wasm32"))]
fn file_menu(app: &mut RingwingApp, ui: &mut egui::Ui) {
    let item = |ui: &mut egui::Ui, label: &str, shortcut: &str, tooltip: &str| {
        ui.add(egui::Button::new(label).shortcut_text(shortcut))
            .on_hover_text(tooltip)
            .clicked()
    };
    if item(ui, "Open…", "Ctrl+O", "Open a design JSON") {
        app.commands.push(Command::OpenDialog(Purpose::Open));
    }
    if item(
        ui,
        "Save",
        "Ctrl+S",
        "Save the design as JSON (SI units) at the path below",
    ) {
        app.commands.push(Command::Save);
    }
    if item(
        ui,
        "Save As…",
        "Ctrl+Shift+S",
        "Save the design as JSON in a file chosen, and keep saving there",
    ) {
        app.commands.push(Command::OpenDialog(Purpose::SaveAs));
    }
    ui.add_enabled_ui(!app.saved.recent.is_empty(), |ui| {
        ui.menu_button("Open Recent", |ui| {
            for path in &app.saved.recent {
                if ui
                    .button(super::file_label(path))
                    .on_hover_text(path.as_str())
                    .clicked()
                {
                    app.commands.push(Command::OpenRecent(path.clone()));
                }
            }
        })
    });
    ui.separator();
    ui.horizontal(|ui| {
        let label = ui.label("path");
        ui.add(egui::TextEdit::singleline(&mut app.saved.path).desired_width(180.0))
            .labelled_by(label.id)
            .on_hover_text("Where Save writes and Load reads the design JSON");
        if ui
            .button("Load")
            .on_hover_text("Load the design JSON at the typed path")
            .clicked()
        {
            app.commands.push(Command::Load);
        }
    });
    ui.separator();
    for (label, tooltip, purpose) in [
        (
            "Export CSV…",
            "The plotted frequency response and start-up transient as CSV",
            Purpose::ExportCsv,
        ),
        (
            "Export SVG…",
            "The structure to scale as SVG, at rest and at the forced response's largest \
             amplitude, with its scale bar",
            Purpose::ExportSvg,
        ),
        (
            "Export PNG…",
            "The canvas as it is drawn, as a PNG picture",
            Purpose::ExportPng,
        ),
    ] {
        if item(ui, label, "", tooltip) {
            app.commands.push(Command::OpenDialog(purpose));
        }
    }
}

/// The file controls in the browser: Save, Load… and the exports as
/// buttons (downloads and the file picker).
#[cfg(target_arch = "wasm32")]
pub fn files_ui(app: &mut RingwingApp, ui: &mut egui::Ui) {
    for (name, label, tooltip, command) in [
        (
            "save",
            "Save",
            "Download the design as JSON (SI units)",
            Command::Save,
        ),
        (
            "load",
            "Load…",
            "Open a design JSON from a file",
            Command::Load,
        ),
        (
            "export csv",
            "Export CSV",
            "Download the plotted frequency response and start-up transient as CSV",
            Command::OpenDialog(Purpose::ExportCsv),
        ),
        (
            "export svg",
            "Export SVG",
            "The structure to scale as SVG, at rest and at the forced response's largest \
             amplitude, with its scale bar",
            Command::OpenDialog(Purpose::ExportSvg),
        ),
        (
            "export png",
            "Export PNG",
            "The structure to scale as for Export SVG, drawn as a PNG picture",
            Command::OpenDialog(Purpose::ExportPng),
        ),
    ] {
        let button = ui.button(label).on_hover_text(tooltip);
        app.layout.controls.push((name, button.rect));
        if button.clicked() {
            app.commands.push(command);
        }
    }
}

/// What the file commands leave for the frame's end and later frames
/// (natively): a dialog to open or open, and the canvas's PNG on its way.
#[cfg(not(target_arch = "wasm32"))]
#[derive(Default)]
pub struct FileJobs {
    /// The dialog asked for this frame.
    request: Option<Purpose>,
    /// The dialog open.
    dialog: super::dialogs::Dialog,
    /// Where the canvas's PNG goes, once asked for this frame.
    png_requested: Option<String>,
    /// Where it goes, and the screenshot when it arrives.
    png_waiting: Option<(String, ScreenshotSlot)>,
}

/// Where a screenshot's callback leaves the frame's picture.
#[cfg(not(target_arch = "wasm32"))]
type ScreenshotSlot = Arc<Mutex<Option<Arc<egui::ColorImage>>>>;

/// Asks for `purpose`'s dialog at the frame's end ([`start_requests`]); in
/// the browser, where the download is the dialog, the export runs now.
pub fn request(app: &mut RingwingApp, purpose: Purpose) {
    #[cfg(not(target_arch = "wasm32"))]
    {
        app.files.request = Some(purpose);
    }
    #[cfg(target_arch = "wasm32")]
    match purpose {
        Purpose::Open => load(app),
        Purpose::SaveAs => save(app),
        Purpose::ExportCsv => export_csv(app),
        Purpose::ExportSvg => export_svg(app),
        Purpose::ExportPng => export_png(app),
    }
}

/// At the frame's end (natively): opens the dialog asked for (proposing
/// the typed path's folder and name), and asks for the frame's screenshot
/// when the canvas's PNG is.
#[cfg(not(target_arch = "wasm32"))]
pub fn start_requests(app: &mut RingwingApp, ctx: &egui::Context) {
    if let Some(purpose) = app.files.request.take() {
        let typed = std::path::absolute(&app.saved.path)
            .unwrap_or_else(|_| std::path::PathBuf::from(&app.saved.path));
        let folder = typed
            .parent()
            .map(std::path::Path::to_path_buf)
            .unwrap_or_default();
        let stem = typed
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("design")
            .to_owned();
        let file_name = format!("{stem}.{}", purpose.filter().1);
        app.files.dialog.open(ctx, purpose, folder, file_name);
    }
    if let Some(target) = app.files.png_requested.take() {
        let slot = Arc::new(Mutex::new(None));
        let filled = Arc::clone(&slot);
        let repaint = ctx.clone();
        ctx.send_viewport_cmd(egui::ViewportCommand::Screenshot(
            egui::ScreenshotCallback::new(move |image| {
                if let Ok(mut slot) = filled.lock() {
                    *slot = Some(image);
                }
                repaint.request_repaint();
            }),
        ));
        app.files.png_waiting = Some((target, slot));
    }
}

/// At the frame's start (natively): carries out a dialog's answer, and
/// writes the canvas's PNG once its screenshot has arrived.
#[cfg(not(target_arch = "wasm32"))]
pub fn receive(app: &mut RingwingApp, ctx: &egui::Context) {
    if let Some((purpose, path)) = app.files.dialog.answer() {
        app.answer_dialog(purpose, path);
    }
    let arrived = app
        .files
        .png_waiting
        .as_ref()
        .and_then(|(_, slot)| slot.lock().ok().and_then(|mut image| image.take()));
    let (Some(image), Some((target, _))) = (arrived, app.files.png_waiting.take()) else {
        return;
    };
    let Some(view) = app.layout.view else {
        app.message = Some("nothing to export: the canvas has not been drawn".to_owned());
        return;
    };
    let canvas = image.region(&view.rect, Some(ctx.pixels_per_point()));
    match png_bytes(&canvas) {
        Ok(bytes) => write_png(app, &target, &bytes),
        Err(e) => app.message = Some(format!("cannot encode the canvas as PNG: {e}")),
    }
}

/// `image` encoded as an 8-bit RGBA PNG.
#[cfg(not(target_arch = "wasm32"))]
pub fn png_bytes(image: &egui::ColorImage) -> Result<Vec<u8>, png::EncodingError> {
    let [width, height] = image.size;
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, width as u32, height as u32);
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header()?;
    let data: Vec<u8> = image
        .pixels
        .iter()
        .flat_map(|c| c.to_srgba_unmultiplied())
        .collect();
    writer.write_image_data(&data)?;
    writer.finish()?;
    Ok(bytes)
}

/// Writes the canvas's PNG at `path`, and says so; the message says why
/// not.
#[cfg(not(target_arch = "wasm32"))]
fn write_png(app: &mut RingwingApp, path: &str, bytes: &[u8]) {
    match std::fs::write(path, bytes) {
        Ok(()) => app.notice = Some(format!("exported {}", shown_path(path))),
        Err(e) => app.message = Some(format!("cannot write {path}: {e}")),
    }
}

/// Asks for the canvas's PNG at `path` (natively, a dialog's answer).
#[cfg(not(target_arch = "wasm32"))]
pub fn export_png(app: &mut RingwingApp, path: &str) {
    app.files.png_requested = Some(path.to_owned());
}

/// Remembers `path` (made absolute) as the most recent file, at most
/// [`RECENT_FILES`] of them.
#[cfg(not(target_arch = "wasm32"))]
fn remember(app: &mut RingwingApp, path: &str) {
    let path = shown_path(path);
    app.saved.recent.retain(|p| *p != path);
    app.saved.recent.insert(0, path);
    app.saved.recent.truncate(RECENT_FILES);
}

/// How many recent files the File menu lists.
#[cfg(not(target_arch = "wasm32"))]
pub const RECENT_FILES: usize = 8;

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
            remember(app, &path);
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
        Ok(design) => {
            app.apply(Command::OpenFile {
                name: shown_path(&path),
                design,
            });
            if app.message.is_none() {
                remember(app, &path);
            }
        }
        Err(e) => app.message = Some(e),
    }
}

/// Writes the CSV files named after `path` (`STEM.frequency-response.csv`
/// and `STEM.start-up.csv`, for `STEM.csv` or `STEM`); the message says
/// why not.
#[cfg(not(target_arch = "wasm32"))]
pub fn export_csv(app: &mut RingwingApp, path: &str) {
    let stem = path.strip_suffix(".csv").unwrap_or(path);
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

/// Writes the canvas's picture as SVG at `path`; the message says why not.
#[cfg(not(target_arch = "wasm32"))]
pub fn export_svg(app: &mut RingwingApp, path: &str) {
    let Some(text) = picture(app) else {
        app.message = Some("nothing to export: the design has not been solved".to_owned());
        return;
    };
    match std::fs::write(path, text) {
        Ok(()) => app.notice = Some(format!("exported {}", shown_path(path))),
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
    app.message = super::web::download(&name, text.as_bytes(), "image/svg+xml").err();
    if app.message.is_none() {
        app.notice = Some(format!("downloaded {name}"));
    }
}

/// Downloads the picture for a report ([`picture`]) as PNG, drawn by the
/// browser from its SVG; the message says why not.
#[cfg(target_arch = "wasm32")]
fn export_png(app: &mut RingwingApp) {
    let Some(text) = picture(app) else {
        app.message = Some("nothing to export: the design has not been solved".to_owned());
        return;
    };
    let name = format!("{}.png", stem(app));
    app.message = super::web::download_svg_as_png(&name, &text).err();
    if app.message.is_none() {
        app.notice = Some(format!("downloading {name}"));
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
    app.message = super::web::download(&name, text.as_bytes(), "application/json").err();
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
        let failed = super::web::download(&file, text.as_bytes(), "text/csv").err();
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
