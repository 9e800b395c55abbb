//! Native file dialogs (Open, Save As and the exports), each on a thread of
//! its own so that the window keeps drawing while it is open; its answer is
//! read in a later frame and carried out by
//! [`super::RingwingApp::answer_dialog`].

use std::path::PathBuf;
use std::sync::mpsc;

use eframe::egui;

use super::command::Purpose;

impl Purpose {
    /// The dialog's title.
    fn title(self) -> &'static str {
        match self {
            Purpose::Open => "Open a design",
            Purpose::SaveAs => "Save the design as",
            Purpose::ExportCsv => "Export the frequency response and start-up as CSV",
            Purpose::ExportSvg => "Export the structure as SVG",
            Purpose::ExportPng => "Export the canvas as PNG",
        }
    }

    /// The file type offered: its name and extension.
    pub fn filter(self) -> (&'static str, &'static str) {
        match self {
            Purpose::Open | Purpose::SaveAs => ("design JSON", "json"),
            Purpose::ExportCsv => ("CSV", "csv"),
            Purpose::ExportSvg => ("SVG picture", "svg"),
            Purpose::ExportPng => ("PNG picture", "png"),
        }
    }
}

/// The dialog open, if one is.
#[derive(Default)]
pub struct Dialog {
    open: Option<(Purpose, mpsc::Receiver<Option<PathBuf>>)>,
}

impl Dialog {
    /// Whether a dialog is open.
    pub fn is_open(&self) -> bool {
        self.open.is_some()
    }

    /// Opens the dialog for `purpose` in `folder`, proposing `file_name`
    /// where it saves. A request while a dialog is open is ignored (the
    /// open one is in front of the window).
    pub fn open(
        &mut self,
        ctx: &egui::Context,
        purpose: Purpose,
        folder: PathBuf,
        file_name: String,
    ) {
        if self.is_open() {
            return;
        }
        let (send, receive) = mpsc::channel();
        let ctx = ctx.clone();
        let (kind, extension) = purpose.filter();
        std::thread::spawn(move || {
            let dialog = rfd::AsyncFileDialog::new()
                .set_title(purpose.title())
                .add_filter(kind, &[extension])
                .set_directory(folder);
            let chosen = if purpose == Purpose::Open {
                pollster::block_on(dialog.pick_file())
            } else {
                pollster::block_on(dialog.set_file_name(file_name).save_file())
            };
            // The app may have closed meanwhile; then nobody waits.
            let _ = send.send(chosen.map(|file| file.path().to_path_buf()));
            ctx.request_repaint();
        });
        self.open = Some((purpose, receive));
    }

    /// The answer, once it has come: the purpose and the path chosen
    /// (`None`: cancelled, or no dialog could be shown).
    pub fn answer(&mut self) -> Option<(Purpose, Option<PathBuf>)> {
        let (purpose, receive) = self.open.as_ref()?;
        let purpose = *purpose;
        let answer = match receive.try_recv() {
            Ok(path) => path,
            Err(mpsc::TryRecvError::Empty) => return None,
            Err(mpsc::TryRecvError::Disconnected) => None,
        };
        self.open = None;
        Some((purpose, answer))
    }
}
