//! Undo and redo of design edits.

use crate::design::Design;

/// Deepest undo history kept.
const DEPTH: usize = 200;

/// Past and undone designs around the current one.
#[derive(Debug, Clone, Default)]
pub struct History {
    undo: Vec<Design>,
    redo: Vec<Design>,
}

impl History {
    /// Records `previous` before an edit; clears the redo stack.
    pub fn record(&mut self, previous: Design) {
        if self.undo.last() != Some(&previous) {
            self.undo.push(previous);
            if self.undo.len() > DEPTH {
                self.undo.remove(0);
            }
        }
        self.redo.clear();
    }

    /// The design before `current`, if any; `current` becomes redoable.
    pub fn undo(&mut self, current: &Design) -> Option<Design> {
        let previous = self.undo.pop()?;
        self.redo.push(current.clone());
        Some(previous)
    }

    /// The design undone last, if any; `current` becomes undoable.
    pub fn redo(&mut self, current: &Design) -> Option<Design> {
        let next = self.redo.pop()?;
        self.undo.push(current.clone());
        Some(next)
    }

    /// Whether there is anything to undo.
    pub fn can_undo(&self) -> bool {
        !self.undo.is_empty()
    }

    /// Whether there is anything to redo.
    pub fn can_redo(&self) -> bool {
        !self.redo.is_empty()
    }
}
