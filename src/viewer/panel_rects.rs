//! Where the panels lie on screen. They are drawn on egui's background
//! layer, which egui does not count as being over its UI, so without this
//! a scroll over a panel zoomed the camera and a click on a panel's blank
//! space cleared the selection.

use bevy::prelude::*;
use bevy_egui::egui;

/// The panels' rectangles as last drawn, in egui points.
#[derive(Resource, Debug, Default)]
pub(super) struct PanelRects(pub Vec<egui::Rect>);

/// Whether the pointer is over the UI: a window or widget egui knows of,
/// or one of the panels.
pub(super) fn pointer_over_ui(ctx: &egui::Context, panels: &PanelRects) -> bool {
    ctx.egui_wants_pointer_input()
        || ctx.is_pointer_over_egui()
        || ctx
            .pointer_latest_pos()
            .is_some_and(|p| panels.0.iter().any(|r| r.contains(p)))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A context whose pointer last moved to `at`, after one frame.
    fn pointer_at(at: egui::Pos2) -> egui::Context {
        let ctx = egui::Context::default();
        let input = egui::RawInput {
            events: vec![egui::Event::PointerMoved(at)],
            ..Default::default()
        };
        let _ = ctx.run_ui(input, |_| {});
        ctx
    }

    #[test]
    fn the_pointer_is_over_the_ui_inside_a_panel_and_not_beside_it() {
        let panels = PanelRects(vec![egui::Rect::from_min_size(
            egui::Pos2::ZERO,
            egui::vec2(290.0, 600.0),
        )]);
        assert!(pointer_over_ui(
            &pointer_at(egui::pos2(100.0, 300.0)),
            &panels
        ));
        assert!(!pointer_over_ui(
            &pointer_at(egui::pos2(500.0, 300.0)),
            &panels
        ));
        // With no panels drawn yet, nothing is over the UI.
        let none = PanelRects::default();
        assert!(!pointer_over_ui(
            &pointer_at(egui::pos2(100.0, 300.0)),
            &none
        ));
    }
}
