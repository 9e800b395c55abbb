//! What only the browser build does: start in the page's canvas, keep the
//! design in the URL fragment, save designs and CSV as downloads, load a
//! design from a file picker, and publish the shown state for the page's
//! end-to-end test. Persistence in local storage is eframe's own.

use std::cell::RefCell;
use std::rc::Rc;

use eframe::egui;
use wasm_bindgen::{JsCast, JsValue, closure::Closure};

use super::RingwingApp;

thread_local! {
    /// The last published state (see [`state_json`]).
    static STATE: RefCell<String> = RefCell::new(String::from("{}"));
}

/// The shown state as JSON, for the page's test: `flapping_frequency_hz`,
/// `solve_seconds` (the last PRB re-solve), `map_progress` (the
/// design-space map's cells solved so far and the time they took over all
/// frames, once it has started),
/// `fe_flapping_frequency_hz` and `fe_solve_seconds` (once the FE view has
/// solved the design's modes), `fe_largest_rotation_rad` and
/// `fe_start_up_seconds` (once its start-up has run),
/// `message`, `fragment`, `frames`, `backend`, `handles` (each `{label, x, y}`),
/// `symmetric`, `controls` (the named buttons: `symmetric`, `save`, `load`,
/// `export csv`, `model prb`, `model fe`, `pin reference`, …, each `{x, y}`)
/// and `reference` (the pinned design's name, or null); positions in CSS
/// pixels from the canvas's top left corner.
pub fn state_json() -> String {
    STATE.with(|s| s.borrow().clone())
}

/// A file the picker read: (file name, its text or why it could not be read).
type Picked = (String, Result<String, String>);

/// The page-side state of the app.
pub struct Page {
    ctx: egui::Context,
    /// The fragment last written to or read from the address bar (no `#`).
    written: String,
    /// The file the picker last delivered, not yet opened.
    inbox: Rc<RefCell<Option<Picked>>>,
    frames: u64,
    /// The wgpu backend the canvas renders with (`Gl` for WebGL2,
    /// `BrowserWebGpu`), or `none` without wgpu.
    backend: String,
    /// The design and preset whose fragment was last computed, and that
    /// fragment: recomputed only when the design changes, not every frame.
    fragment_of: Option<(crate::design::Design, String, Option<String>)>,
}

impl Page {
    fn new(ctx: egui::Context) -> Page {
        Page {
            ctx,
            written: String::new(),
            inbox: Rc::new(RefCell::new(None)),
            frames: 0,
            backend: String::from("none"),
            fragment_of: None,
        }
    }
}

fn document() -> Option<web_sys::Document> {
    web_sys::window().and_then(|w| w.document())
}

fn location_hash() -> String {
    web_sys::window()
        .and_then(|w| w.location().hash().ok())
        .unwrap_or_default()
}

/// Starts the app in `<canvas id="ringwing_canvas">`. A design in the URL
/// fragment is opened (a rejected one opens Design 3 and says why); without
/// one, the design kept in local storage. If the app cannot start (no WebGL2
/// or WebGPU), the reason is shown in the element `ringwing_error` instead of
/// a blank canvas.
pub fn start() {
    wasm_bindgen_futures::spawn_local(async {
        let Some(document) = document() else {
            return;
        };
        let show = |id: &str, text: Option<&str>| {
            if let Some(el) = document.get_element_by_id(id) {
                match text {
                    Some(t) => {
                        el.set_text_content(Some(t));
                        let _ = el.remove_attribute("hidden");
                    }
                    None => {
                        let _ = el.set_attribute("hidden", "");
                    }
                }
            }
        };
        let Some(canvas) = document
            .get_element_by_id("ringwing_canvas")
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        else {
            show(
                "ringwing_error",
                Some("ringwing: the page has no canvas with id ringwing_canvas"),
            );
            return;
        };
        let started = eframe::WebRunner::new()
            .start(
                canvas,
                eframe::WebOptions::default(),
                Box::new(|cc| {
                    let mut app = RingwingApp::new(cc);
                    let mut page = Page::new(cc.egui_ctx.clone());
                    if let Some(rs) = &cc.wgpu_render_state {
                        page.backend = format!("{:?}", rs.adapter.get_info().backend);
                    }
                    let hash = location_hash();
                    let fragment = hash.strip_prefix('#').unwrap_or(&hash);
                    if !fragment.is_empty() {
                        app.open_link(fragment);
                        page.written = fragment.to_owned();
                    }
                    app.page = Some(page);
                    Ok(Box::new(app))
                }),
            )
            .await;
        show("ringwing_loading", None);
        if let Err(e) = started {
            show(
                "ringwing_error",
                Some(&format!(
                    "ringwing could not start: {}. It needs WebAssembly and WebGL2 or WebGPU.",
                    e.as_string().unwrap_or_else(|| format!("{e:?}"))
                )),
            );
        }
    });
}

/// Once per frame: open a picked file, follow a fragment typed into the
/// address bar, write the current design's fragment, publish the state.
pub fn each_frame(app: &mut RingwingApp) {
    let Some(page) = app.page.as_mut() else {
        return;
    };
    page.frames += 1;
    let picked = page.inbox.borrow_mut().take();
    if let Some((name, text)) = picked {
        match text
            .and_then(|t| crate::design::Design::from_json(&t, &name).map_err(|e| e.to_string()))
        {
            Ok(design) => app.commands.push(super::Command::OpenFile { name, design }),
            Err(e) => app.message = Some(e),
        }
    }
    let hash = location_hash();
    let typed = hash.strip_prefix('#').unwrap_or(&hash).to_owned();
    if let Some(page) = app.page.as_mut()
        && !typed.is_empty()
        && typed != page.written
    {
        page.written = typed.clone();
        // Opened by this frame's apply; the fragment is written back from
        // the next frame on, once it is the design shown.
        app.commands.push(super::Command::OpenLink(typed));
        return;
    }
    let fresh = app.page.as_ref().is_some_and(|p| {
        p.fragment_of
            .as_ref()
            .is_some_and(|(d, preset, _)| *d == app.saved.design && *preset == app.saved.preset)
    });
    if !fresh {
        let computed = (
            app.saved.design.clone(),
            app.saved.preset.clone(),
            app.link_fragment(),
        );
        if let Some(page) = app.page.as_mut() {
            page.fragment_of = Some(computed);
        }
    }
    let fragment = app
        .page
        .as_ref()
        .and_then(|p| p.fragment_of.as_ref())
        .and_then(|(_, _, f)| f.clone());
    let fe_flapping = app.fe_flapping_hz();
    let fe_seconds = app.fe_solve_seconds();
    let fe_rotation = app.fe_largest_rotation();
    let fe_start_up_seconds = app.fe_start_up_seconds();
    let Some(page) = app.page.as_mut() else {
        return;
    };
    if let Some(f) = &fragment
        && *f != page.written
    {
        let replaced = web_sys::window()
            .and_then(|w| w.history().ok())
            .map(|h| h.replace_state_with_url(&JsValue::NULL, "", Some(&format!("#{f}"))));
        if matches!(replaced, Some(Ok(()))) {
            page.written = f.clone();
        }
    }
    let handles: Vec<_> = app
        .layout
        .handle_positions
        .iter()
        .map(|(h, p)| serde_json::json!({ "label": h.label(), "x": p.x, "y": p.y }))
        .collect();
    let controls: serde_json::Map<_, _> = app
        .layout
        .controls
        .iter()
        .map(|(name, r)| {
            let centre = r.center();
            (
                (*name).to_owned(),
                serde_json::json!({ "x": centre.x, "y": centre.y }),
            )
        })
        .collect();
    let state = serde_json::json!({
        "flapping_frequency_hz": app.jobs.shown_flapping_hz,
        "solve_seconds": app.jobs.solved.as_ref().map(|s| s.solve_time.as_secs_f64()),
        "map_progress": app.map.job().map(|j| serde_json::json!({
            "cells": j.cells().len(),
            "seconds": j.solving_seconds(),
        })),
        "fe_flapping_frequency_hz": fe_flapping,
        "fe_solve_seconds": fe_seconds,
        "fe_largest_rotation_rad": fe_rotation,
        "fe_start_up_seconds": fe_start_up_seconds,
        "message": app.message,
        "notice": app.notice,
        "fragment": fragment,
        "frames": page.frames,
        "backend": page.backend,
        "handles": handles,
        "symmetric": app.saved.symmetric,
        "controls": controls,
        "reference": app.reference.as_ref().map(|r| r.label.clone()),
    });
    STATE.with(|s| *s.borrow_mut() = state.to_string());
}

/// Offers `bytes` as a download named `name`, of type `mime`.
pub fn download(name: &str, bytes: &[u8], mime: &str) -> Result<(), String> {
    let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options)
        .map_err(|e| format!("cannot offer {name} for download: blob {e:?}"))?;
    download_blob(name, &blob)
}

/// Offers `blob` as a download named `name`.
fn download_blob(name: &str, blob: &web_sys::Blob) -> Result<(), String> {
    let fail = |what: &str, e: JsValue| format!("cannot offer {name} for download: {what} {e:?}");
    let url = web_sys::Url::create_object_url_with_blob(blob).map_err(|e| fail("url", e))?;
    let anchor = document()
        .ok_or("the page has no document")?
        .create_element("a")
        .map_err(|e| fail("link", e))?
        .dyn_into::<web_sys::HtmlAnchorElement>()
        .map_err(|_| format!("cannot offer {name} for download"))?;
    anchor.set_href(&url);
    anchor.set_download(name);
    anchor.click();
    // Revoked a little later: some browsers still read the blob after the
    // click returns.
    let revoke = Closure::once_into_js(move || {
        let _ = web_sys::Url::revoke_object_url(&url);
    });
    web_sys::window()
        .ok_or("the page has no window")?
        .set_timeout_with_callback_and_timeout_and_arguments_0(revoke.unchecked_ref(), 10_000)
        .map(|_| ())
        .map_err(|e| fail("timer", e))
}

/// Pixels per CSS pixel of the PNG drawn from an SVG picture: its
/// millimetres at 4 × 96 dots an inch.
const PNG_SCALE: u32 = 4;

/// Offers the SVG document `svg` drawn as a PNG, named `name`: the browser
/// decodes the picture, draws it on a white canvas of its own at
/// [`PNG_SCALE`] times its size and encodes that; the download follows
/// when it is ready. What fails after the picture was handed over fails
/// silently (no download).
pub fn download_svg_as_png(name: &str, svg: &str) -> Result<(), String> {
    let fail = |what: &str, e: JsValue| format!("cannot draw {name}: {what} {e:?}");
    let document = document().ok_or("the page has no document")?;
    let parts = js_sys::Array::of1(&JsValue::from_str(svg));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type("image/svg+xml");
    let blob = web_sys::Blob::new_with_str_sequence_and_options(&parts, &options)
        .map_err(|e| fail("blob", e))?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(|e| fail("url", e))?;
    let image = web_sys::HtmlImageElement::new().map_err(|e| fail("image", e))?;
    let canvas = document
        .create_element("canvas")
        .map_err(|e| fail("canvas", e))?
        .dyn_into::<web_sys::HtmlCanvasElement>()
        .map_err(|_| format!("cannot draw {name}"))?;
    let name = name.to_owned();
    let decoded = image.clone();
    let source = url.clone();
    let on_load = Closure::once_into_js(move || {
        let _ = web_sys::Url::revoke_object_url(&source);
        let (width, height) = (
            decoded.natural_width() * PNG_SCALE,
            decoded.natural_height() * PNG_SCALE,
        );
        canvas.set_width(width);
        canvas.set_height(height);
        let Some(context) = canvas
            .get_context("2d")
            .ok()
            .flatten()
            .and_then(|c| c.dyn_into::<web_sys::CanvasRenderingContext2d>().ok())
        else {
            return;
        };
        context.set_fill_style_str("white");
        context.fill_rect(0.0, 0.0, f64::from(width), f64::from(height));
        if context
            .draw_image_with_html_image_element_and_dw_and_dh(
                &decoded,
                0.0,
                0.0,
                f64::from(width),
                f64::from(height),
            )
            .is_err()
        {
            return;
        }
        let on_blob = Closure::once_into_js(move |png: Option<web_sys::Blob>| {
            if let Some(png) = png {
                let _ = download_blob(&name, &png);
            }
        });
        let _ = canvas.to_blob(on_blob.unchecked_ref());
    });
    image.set_onload(Some(on_load.unchecked_ref()));
    image.set_src(&url);
    Ok(())
}

/// Reads a design JSON dropped onto the page; its text arrives in a later
/// frame, and is opened as a picked file is.
pub fn read_dropped(app: &mut RingwingApp, file: egui::DroppedFileHandle) -> Result<(), String> {
    let Some(page) = app.page.as_ref() else {
        return Err("no page".to_owned());
    };
    let inbox = Rc::clone(&page.inbox);
    let ctx = page.ctx.clone();
    wasm_bindgen_futures::spawn_local(async move {
        let name = file.path().file_name().map_or_else(
            || "the dropped file".to_owned(),
            |n| n.to_string_lossy().into_owned(),
        );
        let text = file
            .bytes_async()
            .await
            .map_err(|e| format!("cannot read {name}: {e}"))
            .and_then(|bytes| super::files::design_text(&name, bytes));
        *inbox.borrow_mut() = Some((name, text));
        ctx.request_repaint();
    });
    Ok(())
}

/// Opens the browser's file picker for a design JSON; the file's text
/// arrives in a later frame.
pub fn pick_design(app: &mut RingwingApp) -> Result<(), String> {
    let Some(page) = app.page.as_ref() else {
        return Err("no page".to_owned());
    };
    let fail = |e: JsValue| format!("cannot open the file picker: {e:?}");
    let input = document()
        .ok_or("the page has no document")?
        .create_element("input")
        .map_err(fail)?
        .dyn_into::<web_sys::HtmlInputElement>()
        .map_err(|_| "cannot open the file picker".to_owned())?;
    input.set_type("file");
    input.set_accept(".json,application/json");
    let inbox = Rc::clone(&page.inbox);
    let ctx = page.ctx.clone();
    let picker = input.clone();
    let on_change = Closure::once_into_js(move || {
        let Some(file) = picker.files().and_then(|f| f.get(0)) else {
            return;
        };
        if file.size() > super::files::MAX_DESIGN_FILE_BYTES as f64 {
            *inbox.borrow_mut() = Some((
                file.name(),
                Err(super::files::too_large(&file.name(), file.size())),
            ));
            ctx.request_repaint();
            return;
        }
        wasm_bindgen_futures::spawn_local(async move {
            let name = file.name();
            let text = wasm_bindgen_futures::JsFuture::from(file.text())
                .await
                .map_err(|e| format!("cannot read {name}: {e:?}"))
                .and_then(|v| v.as_string().ok_or(format!("{name} is not text")));
            *inbox.borrow_mut() = Some((name, text));
            ctx.request_repaint();
        });
    });
    input.set_onchange(Some(on_change.unchecked_ref()));
    input.click();
    Ok(())
}
