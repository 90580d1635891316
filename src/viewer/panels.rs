//! The egui panels: where the run is, the controls, the view, the brick
//! inspector, live charts, the config editor and the build-order scrubber.

use super::color_mode::ColorMode;
use super::config_edit::{ConfigEditor, save};
use super::history::History;
use super::hot_reload::WatchedConfig;
use super::panel_rects::PanelRects;
use super::playback::{PlayCommand, Playback, SHORTCUTS};
use super::run_summary::RunSummaries;
use super::view::{Selected, Slice, ViewSettings, VoxelStageView};
use crate::automaton::ecs_grid::brick_of;
use crate::automaton::rules::energy::{EnergyTerms, brick_terms};
use crate::automaton::rules::merge_rule::MergeFailure;
use crate::automaton::rules::probe::{NoMerge, candidates};
use crate::automaton::{CaClock, CaConfig, CaPhase, LayerTrace, StepStats};
use crate::brick::{BestMerge, BrickColor, BrickDims, GridPos, MergeFails, Occupancy};
use crate::config::BrickLibrary;
use crate::connect::ConnectReport;
use crate::instruct::BuildPlan;
use crate::pipeline::{PipelineFailure, PipelineRequest, PipelineState, restart};
use crate::refine::NextRefinePass;
use bevy::prelude::*;
use bevy_egui::{EguiContext, EguiPrimaryContextPass, PrimaryEguiContext, egui};

pub(super) fn plugin(app: &mut App) {
    app.init_resource::<MeasuredRate>()
        .init_resource::<PanelRects>()
        .add_systems(EguiPrimaryContextPass, ui);
}

/// The time steps really run per second and the frame time, over the last
/// second: what the speed slider asks for is not always what a slow machine
/// gives, and a class should see which.
#[derive(Resource, Debug, Default)]
struct MeasuredRate {
    /// (seconds since start, steps run so far), one a frame.
    samples: std::collections::VecDeque<(f64, u64)>,
}

impl MeasuredRate {
    /// Adds this frame's sample; returns steps per second and seconds per
    /// frame over the samples of the last second.
    fn record(&mut self, now: f64, steps: u64) -> (f64, f64) {
        if self.samples.back().is_some_and(|&(_, s)| steps < s) {
            self.samples.clear(); // a restart
        }
        self.samples.push_back((now, steps));
        while self.samples.len() > 2 && now - self.samples[0].0 > 1.0 {
            self.samples.pop_front();
        }
        let (t0, s0) = self.samples[0];
        let span = now - t0;
        if span <= 0.0 {
            return (0.0, 0.0);
        }
        let frames = (self.samples.len() - 1) as f64;
        ((steps - s0) as f64 / span, span / frames)
    }
}

fn ui(world: &mut World) {
    let Ok(mut ctx) = world
        .query_filtered::<&mut EguiContext, With<PrimaryEguiContext>>()
        .single_mut(world)
    else {
        return;
    };
    let ctx = ctx.get_mut().clone();
    let mut root = egui::Ui::new(
        ctx.clone(),
        "viewer".into(),
        egui::UiBuilder::new()
            .layer_id(egui::LayerId::background())
            .max_rect(ctx.viewport_rect()),
    );
    let status = egui::Panel::bottom("status").show(&mut root, |ui| status_line(world, ui));
    let run = egui::Panel::left("run")
        .default_size(290.0)
        .show(&mut root, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                stage_panel(world, ui);
                super::info::info_panel(world, ui);
                ui.separator();
                controls_panel(world, ui);
                ui.separator();
                view_panel(world, ui);
                ui.separator();
                inspector_panel(world, ui);
            });
        });
    let charts = egui::Panel::right("charts")
        .default_size(320.0)
        .show(&mut root, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                charts_panel(world, ui);
                ui.separator();
                config_panel(world, ui);
                ui.separator();
                build_panel(world, ui);
            });
        });
    world.resource_mut::<PanelRects>().0 = vec![
        status.response.rect,
        run.response.rect,
        charts.response.rect,
    ];
}

/// Always in view: a config that failed to load or save, where the last
/// save or export went, and whether the panel holds edits not yet run.
fn status_line(world: &World, ui: &mut egui::Ui) {
    let editor = world.resource::<ConfigEditor>();
    let running = &world.resource::<PipelineRequest>().settings.config;
    ui.horizontal_wrapped(|ui| {
        ui.label(egui::RichText::new(stage_line(world)).strong());
        if let Some(e) = &editor.error {
            ui.separator();
            ui.colored_label(egui::Color32::LIGHT_RED, e);
        }
        if editor.draft.config != *running {
            ui.separator();
            ui.colored_label(
                egui::Color32::YELLOW,
                "config edited: press rerun to run it, or save",
            );
        }
        if let Some(note) = &editor.saved_note {
            ui.separator();
            ui.label(note);
        }
    });
}

/// A one-line account of where the pipeline is.
pub fn stage_line(world: &World) -> String {
    let state = *world.resource::<State<PipelineState>>().get();
    match state {
        PipelineState::Load => "load".into(),
        PipelineState::Voxelize => "voxelize".into(),
        PipelineState::Preprocess => "preprocess".into(),
        PipelineState::Paint => "paint".into(),
        PipelineState::Optimize => {
            let clock = world.resource::<CaClock>();
            let max = world
                .get_resource::<CaConfig>()
                .map_or(0, |c| c.optimizer.max_iterations);
            format!(
                "optimize: layer {} of {}, step {} of {max}",
                clock.layer + 1,
                clock.layers,
                clock.step
            )
        }
        PipelineState::Refine => format!("refine: {}", world.resource::<NextRefinePass>().0.name()),
        PipelineState::Connect => {
            let r = world.resource::<ConnectReport>();
            format!(
                "connect: round {}, {} components, {} weak points reinforced, {} bridging voxels",
                r.rounds + 1,
                r.components_after,
                r.outcome.reinforcements,
                r.bridging_voxels.len()
            )
        }
        PipelineState::Stability => "stability".into(),
        PipelineState::Instruct => "order".into(),
        PipelineState::Done => match world.get_resource::<BuildPlan>() {
            Some(plan) if plan.diagnosis.buildable => "done: buildable, one piece".into(),
            Some(_) => "done: not buildable".into(),
            None => "done".into(),
        },
        PipelineState::Failed => "failed".into(),
    }
}

fn stage_panel(world: &mut World, ui: &mut egui::Ui) {
    ui.heading("Legolizer");
    let input = world
        .resource::<PipelineRequest>()
        .input
        .display()
        .to_string();
    ui.label(format!("model: {input}"));
    ui.label(egui::RichText::new(format!("stage: {}", stage_line(world))).strong());
    let stages = [
        "voxelize",
        "preprocess",
        "paint",
        "optimize",
        "refine",
        "connect",
        "stability",
        "order",
        "done",
    ];
    let state = *world.resource::<State<PipelineState>>().get();
    let at = match state {
        PipelineState::Load | PipelineState::Voxelize => 0,
        PipelineState::Preprocess => 1,
        PipelineState::Paint => 2,
        PipelineState::Optimize => 3,
        PipelineState::Refine => 4,
        PipelineState::Connect => 5,
        PipelineState::Stability => 6,
        PipelineState::Instruct => 7,
        PipelineState::Done | PipelineState::Failed => 8,
    };
    ui.horizontal_wrapped(|ui| {
        for (i, s) in stages.iter().enumerate() {
            let text = egui::RichText::new(*s);
            ui.label(if i == at {
                text.strong().underline()
            } else if i < at {
                text
            } else {
                text.weak()
            });
            if i + 1 < stages.len() {
                ui.label(">");
            }
        }
    });
    if let Some(clock) = world.get_resource::<CaClock>()
        && state == PipelineState::Optimize
        && clock.layers > 0
    {
        ui.add(egui::ProgressBar::new(
            clock.layer.max(0) as f32 / clock.layers as f32,
        ));
    }
    if let Some(error) = &world.resource::<PipelineFailure>().0 {
        ui.colored_label(egui::Color32::LIGHT_RED, error.to_string());
    }
    if let Some(plan) = world.get_resource::<BuildPlan>() {
        let color = if plan.diagnosis.buildable {
            egui::Color32::LIGHT_GREEN
        } else {
            egui::Color32::LIGHT_RED
        };
        ui.colored_label(color, plan.diagnosis.summary());
        for line in world.resource::<RunSummaries>().lines() {
            ui.small(line);
        }
    }
}

fn controls_panel(world: &mut World, ui: &mut egui::Ui) {
    let mut p = world.resource_mut::<Playback>();
    ui.horizontal_wrapped(|ui| {
        let play = if p.playing { "⏸ pause" } else { "▶ play" };
        let buttons = [
            (play, PlayCommand::TogglePlay, "run the automaton at the speed below, or stop it"),
            ("step", PlayCommand::Step, "one time step: all six phases once; past the automaton, one refinement pass or connect round"),
            ("phase", PlayCommand::Phase, "only the next phase of the time step, to see what each does"),
            ("layer", PlayCommand::Layer, "every remaining step of the active layer"),
            ("to end", PlayCommand::ToEnd, "every remaining stage, as fast as it goes"),
            ("restart", PlayCommand::Restart, "start the run over from loading the model"),
            ("back", PlayCommand::Back, "take back the last step run by hand (step or phase), as many as you ran"),
        ];
        for (label, command, tip) in buttons {
            if ui.button(label).on_hover_text(tip).clicked() {
                p.command(command);
            }
        }
    });
    let (next, mid_step) = (p.next_phase, p.mid_step());
    let mut flat_out = p.steps_per_second.is_none();
    let mut rate = p.steps_per_second.unwrap_or(60.0);
    ui.horizontal(|ui| {
        ui.label("speed");
        ui.add_enabled(
            !flat_out,
            egui::Slider::new(&mut rate, 1.0..=2000.0)
                .logarithmic(true)
                .suffix(" steps/s"),
        )
        .on_hover_text("time steps per second while playing; a slow frame runs several");
        ui.checkbox(&mut flat_out, "max")
            .on_hover_text("as many steps as fit in each frame");
    });
    p.steps_per_second = if flat_out { None } else { Some(rate) };
    let now = world.resource::<Time<Real>>().elapsed_secs_f64();
    let steps = world.get_resource::<CaClock>().map_or(0, |c| c.total_steps);
    let (real, frame) = world.resource_mut::<MeasuredRate>().record(now, steps);
    ui.small(format!(
        "running at {real:.0} steps/s, {:.0} ms a frame",
        frame * 1e3
    ));
    let keys: Vec<String> = SHORTCUTS
        .iter()
        .map(|(_, k, c)| format!("{k}: {c:?}"))
        .collect();
    ui.small(format!("keys — {}", keys.join(", ")));
    phases_panel(world, ui, next, mid_step);
}

/// What each phase of the last time step did, from the systems' own
/// counts, and what the next phase will do.
fn phases_panel(world: &World, ui: &mut egui::Ui, next: CaPhase, mid_step: bool) {
    if *world.resource::<State<PipelineState>>().get() != PipelineState::Optimize {
        return;
    }
    let stats = world.resource::<StepStats>();
    let stepped = world.resource::<CaClock>().total_steps > 0 || mid_step;
    ui.strong(if mid_step {
        "this step so far"
    } else {
        "last step"
    });
    if stepped {
        // Mid-step, the phases before the next one; else the whole step.
        let run = CaPhase::ORDER
            .iter()
            .take_while(|&&p| !mid_step || p != next);
        for &phase in run {
            ui.label(stats.did(phase));
        }
    } else {
        ui.label("no step yet: press step or phase");
    }
    let first_step = world.resource::<CaClock>().step == 0;
    ui.label(egui::RichText::new(format!("next phase: {}", next.name())).strong());
    if next == CaPhase::LayerStart && !first_step {
        ui.label("Nothing to do on this step: only a layer's first step starts it.");
    } else {
        ui.label(next.explanation());
    }
}

fn view_panel(world: &mut World, ui: &mut egui::Ui) {
    let layers = world
        .get_resource::<Occupancy>()
        .map_or(1, |o| o.dims().y as i32);
    let mut view = world.resource_mut::<ViewSettings>();
    egui::ComboBox::from_label("colour")
        .selected_text(view.color_mode.label())
        .show_ui(ui, |ui| {
            for m in ColorMode::ALL {
                ui.selectable_value(&mut view.color_mode, m, m.label())
                    .on_hover_text(m.legend());
            }
        });
    ui.small(view.color_mode.legend());
    let (mut kind, mut k) = match view.slice {
        Slice::All => (0, layers - 1),
        Slice::UpTo(k) => (1, k),
        Slice::Only(k) => (2, k),
    };
    ui.horizontal(|ui| {
        ui.radio_value(&mut kind, 0, "all layers").on_hover_text(
            "every layer (while optimizing, up to the active one when following it)",
        );
        ui.radio_value(&mut kind, 1, "up to")
            .on_hover_text("the layers from the table up to the chosen one");
        ui.radio_value(&mut kind, 2, "only")
            .on_hover_text("the chosen layer alone");
    });
    if kind != 0 {
        ui.add(egui::Slider::new(&mut k, 0..=(layers - 1).max(0)).text("layer"));
    }
    view.slice = match kind {
        1 => Slice::UpTo(k),
        2 => Slice::Only(k),
        _ => Slice::All,
    };
    ui.checkbox(
        &mut view.follow_layer,
        "follow the active layer while optimizing",
    )
    .on_hover_text("hide the layers above the one being optimized and centre the view on it");
    ui.checkbox(&mut view.show_arrows, "best-merge arrows (phase 1)")
        .on_hover_text("an arrow from each active brick to the neighbour it picked to merge with");
    ui.checkbox(&mut view.show_changes, "outline what the last step made")
        .on_hover_text(
            "white outlines on the bricks the last step merged or split, until the next step",
        );
    ui.checkbox(&mut view.show_weak_points, "outline weak points")
        .on_hover_text("bricks whose removal would split the sculpture in two (after connect)");
    ui.checkbox(&mut view.show_weak_joints, "outline the most loaded joints")
        .on_hover_text(
            "the bricks above the joints that use most of their clutch: yellow, or red past it",
        );
    ui.checkbox(&mut view.show_source, "source mesh overlay")
        .on_hover_text("the model the sculpture was made from, drawn over the bricks");
    let current = view.voxel_stage.map_or("bricks", |s| s.label());
    egui::ComboBox::from_label("show")
        .selected_text(current)
        .show_ui(ui, |ui| {
            ui.selectable_value(&mut view.voxel_stage, None, "bricks")
                .on_hover_text("the sculpture's bricks");
            for s in VoxelStageView::ALL {
                ui.selectable_value(&mut view.voxel_stage, Some(s), s.label());
            }
        });
}

fn inspector_panel(world: &mut World, ui: &mut egui::Ui) {
    ui.strong("brick");
    let Some(entity) = world.resource::<Selected>().0 else {
        ui.label("click a brick to inspect it");
        return;
    };
    let Some(brick) = world.get::<GridPos>(entity).and_then(|p| {
        let d = world.get::<BrickDims>(entity)?;
        let c = world.get::<BrickColor>(entity)?;
        Some(brick_of(p, d, c))
    }) else {
        ui.label("(that brick has merged or split away)");
        return;
    };
    let fails = world.get::<MergeFails>(entity).map_or(0, |f| f.0);
    let settings = world.resource::<PipelineRequest>().settings.clone();
    let label = type_label(&settings.library, brick.dims);
    let colour = match brick.color {
        BrickColor::Ldraw(code) => format!("{} ({code})", settings.full_palette.name_of(code)),
        BrickColor::Wildcard => "any (hidden inside)".to_string(),
    };
    ui.label(format!(
        "brick {label} at stud ({}, {}), layer {}; colour {colour}",
        brick.pos.x, brick.pos.z, brick.pos.y
    ));
    ui.label(format!("failed merges: {fails}"));
    let Some(grid) = world.get_resource::<Occupancy>() else {
        return;
    };
    let t = brick_terms(grid, &brick);
    let w = settings.config.optimizer.weights;
    ui.label("its energy (the seed's Definition 6): count × weight, summed; the probe picks the merge whose brick has the lowest");
    egui::Grid::new("energy").striped(true).show(ui, |ui| {
        for header in ["term", "count", "weight", "cost"] {
            ui.strong(header);
        }
        ui.end_row();
        for ((name, n, weight), meaning) in t.weighted(&w).into_iter().zip(EnergyTerms::MEANINGS) {
            ui.label(name).on_hover_text(meaning);
            ui.label(n.to_string());
            ui.label(format!("{weight:+}"));
            ui.label(format!("{:+}", n as f64 * weight));
            ui.end_row();
        }
        ui.strong("total");
        ui.label("");
        ui.label("");
        ui.strong(format!("{:+}", t.total(&w)));
        ui.end_row();
    });
    for ((name, _, _), meaning) in t.weighted(&w).into_iter().zip(EnergyTerms::MEANINGS) {
        ui.small(format!("{name}: {meaning}"));
    }
    // Phase 1's choice for this brick: every probe and what it offered.
    let chosen = world.get::<BestMerge>(entity).and_then(|b| b.0);
    ui.strong("phase 1: the merges it could make");
    egui::Grid::new("candidates").striped(true).show(ui, |ui| {
        for header in ["probe", "merged", "energy", ""] {
            ui.strong(header);
        }
        ui.end_row();
        let library = &settings.library;
        for c in candidates(grid, &brick, library, &w) {
            let d = c.probe - brick.pos;
            ui.label(format!("({}, {}, {})", d.x, d.y, d.z));
            match c.merge {
                Ok((merged, energy)) => {
                    ui.label(type_label(library, merged.dims));
                    ui.label(format!("{energy:+}"));
                }
                Err(why) => {
                    ui.label(match why {
                        NoMerge::Empty => "no brick there",
                        NoMerge::Refused(MergeFailure::PositionMismatch) => "no whole face shared",
                        NoMerge::Refused(MergeFailure::NotInLibrary) => "size not in the library",
                        NoMerge::Refused(MergeFailure::ColorClash) => "colours differ",
                    });
                    ui.label("");
                }
            }
            ui.label(if chosen == Some(c.probe) {
                "◀ chosen"
            } else {
                ""
            });
            ui.end_row();
        }
    });
    ui.small("probes are offsets from the brick's pivot; the lowest energy wins, ties at random (the last probe phase's pick is marked)");
    ui.label(format!("vertical neighbours: {}", t.num_conn_bricks));
}

/// A size's label in the library ("1x2"), or "?" for one it lacks.
fn type_label(library: &BrickLibrary, dims: UVec3) -> String {
    library
        .find(dims)
        .map_or("?".into(), |t| library.get(t).label())
}

/// What the inventory says is owned: a count, or unlimited without one.
fn owned_text(owned: Option<u32>) -> String {
    owned.map_or("unlimited".into(), |n| n.to_string())
}

fn charts_panel(world: &mut World, ui: &mut egui::Ui) {
    use egui_plot::{Bar, BarChart, Legend, Line, Plot};
    let history = world.resource::<History>().clone();
    let trace = world.resource::<LayerTrace>().clone();
    ui.strong(format!(
        "layer {} cost by time step",
        trace.layer.max(0) + 1
    ))
    .on_hover_text("the active layer's energy after each step; the best is what the layer keeps");
    let (cost, best): (Vec<[f64; 2]>, Vec<[f64; 2]>) = trace
        .costs
        .iter()
        .enumerate()
        .map(|(i, &[cost, best])| {
            let step = i as f64 + 1.0;
            ([step, cost], [step, best])
        })
        .unzip();
    Plot::new("cost")
        .height(120.0)
        .legend(Legend::default())
        .show(ui, |p| {
            p.line(Line::new("cost", cost));
            p.line(Line::new("best so far", best));
        });
    ui.strong("connected pieces over the run").on_hover_text(
        "one point at each layer's end and at each refine pass, connect round and repair",
    );
    Plot::new("components")
        .height(100.0)
        .legend(Legend::default())
        .show(ui, |p| {
            for (stage, name) in [
                (PipelineState::Optimize, "optimize (layer ends)"),
                (PipelineState::Refine, "refine passes"),
                (PipelineState::Connect, "connect rounds"),
                (PipelineState::Stability, "stability repairs"),
            ] {
                let points: Vec<[f64; 2]> = history
                    .components
                    .iter()
                    .enumerate()
                    .filter(|(_, (s, _))| *s == stage)
                    .map(|(i, &(_, n))| [i as f64, n as f64])
                    .collect();
                if !points.is_empty() {
                    p.line(Line::new(name, points));
                }
            }
        });
    ui.strong("bricks per type (used / owned)");
    let library = world.resource::<PipelineRequest>().settings.library.clone();
    let mut used = vec![0u32; library.types.len()];
    for dims in world.query::<&BrickDims>().iter(world) {
        if let Some(t) = library.find(dims.0) {
            used[t as usize] += 1;
        }
    }
    let bars: Vec<Bar> = used
        .iter()
        .enumerate()
        .map(|(i, &u)| Bar::new(i as f64, u as f64).name(library.types[i].label()))
        .collect();
    // Without an inventory the stock is unlimited: no "owned" bars.
    let owned: Vec<Bar> = library
        .types
        .iter()
        .enumerate()
        .filter_map(|(i, t)| {
            let owned = library.owned_total(i as u8)?;
            Some(
                Bar::new(i as f64 + 0.35, owned as f64)
                    .name(format!("{} owned", t.label()))
                    .width(0.3),
            )
        })
        .collect();
    Plot::new("types")
        .height(120.0)
        .legend(Legend::default())
        .show(ui, |p| {
            p.bar_chart(BarChart::new("used", bars).width(0.3));
            p.bar_chart(BarChart::new("owned", owned));
        });
    let labels: Vec<String> = library.types.iter().map(|t| t.label()).collect();
    ui.small(format!("types left to right: {}", labels.join(", ")));
    egui::Grid::new("stock").striped(true).show(ui, |ui| {
        for header in ["type", "used", "owned", "short"] {
            ui.strong(header);
        }
        ui.end_row();
        for (i, t) in library.types.iter().enumerate() {
            if used[i] == 0 {
                continue;
            }
            let owned = library.owned_total(i as u8);
            ui.label(t.label());
            ui.label(used[i].to_string());
            ui.label(owned_text(owned));
            let short = owned.map_or(0, |o| (used[i] as u64).saturating_sub(o as u64));
            ui.label(if short > 0 {
                short.to_string()
            } else {
                "—".into()
            });
            ui.end_row();
        }
    });
}

fn config_panel(world: &mut World, ui: &mut egui::Ui) {
    egui::CollapsingHeader::new("config")
        .default_open(false)
        .show(ui, |ui| {
            let path = world.resource::<WatchedConfig>().path.clone();
            let mut rerun = None;
            {
                let mut editor = world.resource_mut::<ConfigEditor>();
                let c = &mut editor.draft.config;
                egui::Grid::new("config-grid").show(ui, |ui| {
                    // Each weight's row says what its term counts.
                    let row = |ui: &mut egui::Ui, name: &str, v: &mut f64, term: usize| {
                        ui.label(name).on_hover_text(EnergyTerms::MEANINGS[term]);
                        ui.add(egui::DragValue::new(v).speed(0.1));
                        ui.end_row();
                    };
                    let w = &mut c.optimizer.weights;
                    row(ui, "W numBricks", &mut w.num_bricks, 0);
                    row(ui, "W dirAltern", &mut w.dir_altern, 1);
                    row(ui, "W sameVedge", &mut w.same_vedge, 2);
                    row(ui, "W numConnBricks", &mut w.num_conn_bricks, 3);
                    row(ui, "W areaConnBricks", &mut w.area_conn_bricks, 4);
                    row(ui, "W numDistinctColor", &mut w.num_distinct_color, 5);
                    ui.label("max iterations")
                        .on_hover_text("time steps per layer");
                    ui.add(egui::DragValue::new(&mut c.optimizer.max_iterations).range(0..=10_000));
                    ui.end_row();
                    ui.label("merge fail limit").on_hover_text(
                        "failed merges after which a brick may split back into 1x1s",
                    );
                    ui.add(egui::DragValue::new(&mut c.optimizer.merge_fail_limit).range(0..=1000));
                    ui.end_row();
                    ui.label("seed").on_hover_text(
                        "the random ties and splits: the same seed gives the same sculpture",
                    );
                    ui.add(egui::DragValue::new(&mut c.optimizer.seed));
                    ui.end_row();
                    ui.label("resolution")
                        .on_hover_text("voxels along the model's longest axis");
                    ui.add(egui::DragValue::new(&mut c.grid.resolution).range(0..=512));
                    ui.end_row();
                });
                ui.checkbox(&mut c.preprocess.hollow, "hollow")
                    .on_hover_text("keep only a shell of the solid model: fewer bricks inside");
                ui.checkbox(&mut c.refine.enabled, "refine")
                    .on_hover_text("the seed's passes after the automaton: split hanging bricks, fill L-shapes, re-merge, fit quantities");
                ui.checkbox(&mut c.connect.enabled, "connect")
                    .on_hover_text("join every piece into one, or prove where it cannot be");
                // The library this run draws on, with what the inventory
                // says you own of each type.
                let library = &editor.draft.library;
                egui::CollapsingHeader::new(format!(
                    "brick library ({} types)",
                    library.types.len()
                ))
                .show(ui, |ui| {
                    egui::Grid::new("library").striped(true).show(ui, |ui| {
                        for header in ["type", "part", "owned", "split probability"] {
                            ui.strong(header);
                        }
                        ui.end_row();
                        for (i, t) in library.types.iter().enumerate() {
                            ui.label(t.label());
                            ui.label(&t.part);
                            ui.label(owned_text(library.owned_total(i as u8)));
                            ui.label(format!("{}", t.split_probability));
                            ui.end_row();
                        }
                    });
                });
                ui.horizontal(|ui| {
                    if ui.button("rerun").clicked() {
                        rerun = editor.validated();
                    }
                    if let Some(path) = &path
                        && ui.button(format!("save to {}", path.display())).clicked()
                    {
                        let draft = editor.draft.clone();
                        match save(&draft, path) {
                            Ok(()) => editor.saved_note = Some(format!("saved {}", path.display())),
                            Err(e) => editor.error = Some(e.to_string()),
                        }
                    }
                });
                if let Some(e) = &editor.error {
                    ui.colored_label(egui::Color32::LIGHT_RED, e);
                }
                if let Some(n) = &editor.saved_note {
                    ui.small(n);
                }
            }
            if let Some(settings) = rerun {
                let input = world.resource::<PipelineRequest>().input.clone();
                restart(world, PipelineRequest { input, settings });
            }
        });
}

fn build_panel(world: &mut World, ui: &mut egui::Ui) {
    ui.strong("build order");
    let Some(plan) = world.get_resource::<BuildPlan>().cloned() else {
        ui.label("(when the run is done)");
        return;
    };
    let mut view = world.resource_mut::<ViewSettings>();
    let mut on = view.build_step.is_some();
    ui.checkbox(&mut on, "show the build up to a step")
        .on_hover_text(
            "the bricks of the building steps up to the one chosen, its new bricks outlined",
        );
    if on {
        let last = plan.order.steps.len().saturating_sub(1);
        let mut s = view.build_step.unwrap_or(last).min(last);
        ui.add(egui::Slider::new(&mut s, 0..=last).text("step"));
        let step = &plan.order.steps[s];
        ui.label(format!(
            "step {} of {}: {} bricks on layer {}{}",
            s + 1,
            plan.order.steps.len(),
            step.bricks.len(),
            step.layer,
            if step.top_layer > step.layer {
                format!(" and {}", step.top_layer)
            } else {
                String::new()
            }
        ));
        view.build_step = Some(s);
    } else {
        view.build_step = None;
    }
    ui.horizontal(|ui| {
        if ui
            .button("export LDraw, parts, booklet, report")
            .on_hover_text(
                "write the sculpture's files, named after the model, in the working directory",
            )
            .clicked()
        {
            let note = super::export::export(world, &plan);
            world.resource_mut::<ConfigEditor>().saved_note = Some(note);
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_measured_rate_is_steps_over_the_last_second() {
        let mut rate = MeasuredRate::default();
        // 10 frames a second, 3 steps a frame.
        let mut last = (0.0, 0.0);
        for frame in 0..30 {
            last = rate.record(frame as f64 * 0.1, frame * 3);
        }
        assert!((last.0 - 30.0).abs() < 1e-9, "{last:?}");
        assert!((last.1 - 0.1).abs() < 1e-9, "{last:?}");
        // A restart starts the count over.
        assert_eq!(rate.record(3.0, 0), (0.0, 0.0));
    }
}
