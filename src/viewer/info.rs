//! The panel for a class and a tinkerer: what the tool is and how the
//! automaton works, three things to try (one click each), and the shipped
//! sample models and pressure tests to open.

use super::config_edit::ConfigEditor;
use super::playback::Playback;
use crate::automaton::CaPhase;
use crate::pipeline::{PipelineRequest, restart};
use bevy::prelude::*;
use bevy_egui::egui;
use std::path::{Path, PathBuf};

/// The shipped samples: `assets/models` from the working directory, else
/// the crate's.
pub fn samples_dir() -> PathBuf {
    let local = PathBuf::from("assets/models");
    if local.is_dir() {
        local
    } else {
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets/models")
    }
}

/// The 6×2×6 block of the seed's pressure test.
const PRESSURE_TEST: &str = "block-6x2x6.vox";

/// The models in `dir` the viewer opens, by name.
fn models_in(dir: &Path) -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.path())
        .filter(|p| {
            p.extension()
                .and_then(|e| e.to_str())
                .is_some_and(|e| ["obj", "vox", "stl", "ply", "glb", "gltf", "binvox"].contains(&e))
        })
        .collect();
    out.sort();
    out
}

pub(super) fn info_panel(world: &mut World, ui: &mut egui::Ui) {
    egui::CollapsingHeader::new("what is this? (info and things to try)")
        .default_open(false)
        .show(ui, |ui| {
            ui.label(
                "Legolizer turns a 3D model into a LEGO sculpture you can build. The model becomes voxels; every voxel starts as a 1x1 brick; then a cellular automaton merges bricks, layer by layer from the table up.",
            );
            ui.label(
                "Each time step has six phases: layer start, probe (every brick picks its best merge), cluster (picks join bricks into clusters), merge/split, score (the layer's energy) and advance. The energy rewards few large bricks, bricks that cross the layer below, and large neighbours; the layer keeps the lowest energy it reached.",
            );
            ui.label("Afterwards refine, connect and stability make it one piece that stands, and order writes the building steps.");
            ui.strong("three things to try");
            let request = world.resource::<PipelineRequest>().clone();
            let mut run = None;
            if ui
                .button("1. open the 6×2×6 pressure test, paused at step 0")
                .on_hover_text("then press phase (P) to see each phase, or step (S)")
                .clicked()
            {
                run = Some((
                    PipelineRequest {
                        input: samples_dir().join(PRESSURE_TEST),
                        settings: request.settings.clone(),
                    },
                    false,
                ));
            }
            if ui
                .button("2. only 1x1 and 1x2 bricks: rerun")
                .on_hover_text("fewer sizes: more bricks, and see how the layers still cross")
                .clicked()
            {
                let mut settings = request.settings.clone();
                settings.library = settings
                    .library
                    .restricted_to(&["1x1".to_string(), "1x2".to_string()]);
                run = Some((PipelineRequest { settings, ..request.clone() }, true));
            }
            if ui
                .button("3. bricks cost twice as much (numBricks × 2): rerun")
                .on_hover_text("a higher cost per brick makes the automaton merge harder")
                .clicked()
            {
                let mut settings = request.settings.clone();
                settings.config.optimizer.weights.num_bricks *= 2.0;
                run = Some((PipelineRequest { settings, ..request.clone() }, true));
            }
            ui.strong("open a sample");
            let mut chosen = None;
            egui::ComboBox::from_id_salt("samples")
                .selected_text(
                    request
                        .input
                        .file_name()
                        .map_or(String::new(), |n| n.to_string_lossy().into_owned()),
                )
                .show_ui(ui, |ui| {
                    for model in models_in(&samples_dir()) {
                        let name = model.file_name().unwrap_or_default().to_string_lossy();
                        let label = if name.starts_with("block-") {
                            format!("{name} (pressure test)")
                        } else {
                            name.into_owned()
                        };
                        if ui.selectable_label(model == request.input, label).clicked() {
                            chosen = Some(model);
                        }
                    }
                });
            if let Some(input) = chosen {
                run = Some((
                    PipelineRequest {
                        input,
                        settings: request.settings.clone(),
                    },
                    true,
                ));
            }
            if let Some((request, playing)) = run {
                let mut playback = world.resource_mut::<Playback>();
                playback.playing = playing;
                playback.next_phase = CaPhase::ORDER[0];
                // The config panel edits what now runs.
                world.resource_mut::<ConfigEditor>().draft = request.settings.clone();
                restart(world, request);
            }
        });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_samples_include_the_pressure_test_and_only_models() {
        let models = models_in(&samples_dir());
        assert!(models.iter().any(|m| m.ends_with(PRESSURE_TEST)));
        assert!(models.iter().any(|m| m.ends_with("heart-red.obj")));
        // Companion files are not offered.
        assert!(
            !models
                .iter()
                .any(|m| m.extension().is_some_and(|e| e == "mtl" || e == "png"))
        );
    }
}
