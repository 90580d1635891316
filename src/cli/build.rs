//! `legolizer build`: the whole pipeline, then the files to build from.

use super::brick_sizes::restrict_library;
use super::{CliError, Outcome, Overrides, say};
use crate::atomic_write::{OutputSet, check_output};
use crate::automaton::CaClock;
use crate::brick::{BrickColor, Layout, VoxelColors};
use crate::config::Settings;
use crate::connect::ConnectReport;
use crate::instruct::BuildPlan;
use crate::instruct::booklet::{make_booklet, to_html};
use crate::instruct::ldraw::plan_to_ldraw;
use crate::instruct::parts::{part_counts, to_bricklink_xml, to_csv};
use crate::instruct::report::{ReportInput, report_json, shape_of};
use crate::layout_stats::{LayoutStats, layout_stats};
use crate::paint::{PaintReport, PaintSource, color_fidelity};
use crate::pipeline::{
    PipelineRequest, PipelineState, RunTimes, VoxelData, headless_app, run_to_end,
};
use crate::prepare::Prepared;
use crate::refine::RefineReport;
use crate::stability::StabilityReport;
use crate::voxel::GridSpec;
use bevy::prelude::*;
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use std::path::{Path, PathBuf};

#[derive(Args, Debug)]
pub struct BuildArgs {
    /// A mesh (.obj) or voxel model (.vox, .binvox, .json).
    pub input: PathBuf,
    /// The model: LDraw (.ldr) with building steps, multi-part LDraw (.mpd)
    /// with a submodel a subassembly, or the layout as JSON.
    #[arg(short, long)]
    pub output: PathBuf,
    /// The picture booklet (HTML): a cover with the model and its parts,
    /// then a page a step.
    #[arg(long)]
    pub instructions: Option<PathBuf>,
    /// Parts list (CSV): part, name, colour, quantity.
    #[arg(long)]
    pub parts: Option<PathBuf>,
    /// BrickLink XML wanted list.
    #[arg(long)]
    pub bricklink: Option<PathBuf>,
    /// Report (JSON): counts against quantities, energy, components, times.
    #[arg(long)]
    pub report: Option<PathBuf>,
    /// Use only these brick sizes of the library, e.g. `1x1,1x2` (either
    /// orientation).
    #[arg(long, value_delimiter = ',')]
    pub bricks: Option<Vec<String>>,
    #[command(flatten)]
    pub overrides: Overrides,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum ModelFormat {
    Ldraw,
    MultiPartLdraw,
    LayoutJson,
}

fn extension_is(path: &Path, ext: &str) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case(ext))
}

/// Checks the output names before any work is done.
fn check_outputs(args: &BuildArgs) -> Result<ModelFormat, CliError> {
    let format = if extension_is(&args.output, "ldr") {
        ModelFormat::Ldraw
    } else if extension_is(&args.output, "mpd") {
        ModelFormat::MultiPartLdraw
    } else if extension_is(&args.output, "json") {
        ModelFormat::LayoutJson
    } else {
        return Err(CliError::file(
            &args.output,
            "unsupported output type",
            "name the model .ldr (LDraw), .mpd (LDraw with subassemblies) or .json (layout)",
        ));
    };
    for (path, ext, flag) in [
        (&args.parts, "csv", "--parts"),
        (&args.bricklink, "xml", "--bricklink"),
        (&args.report, "json", "--report"),
        (&args.instructions, "html", "--instructions"),
    ] {
        if let Some(p) = path
            && !extension_is(p, ext)
        {
            return Err(CliError::file(
                p,
                format!("{flag} writes .{ext}"),
                format!("name it something.{ext}"),
            ));
        }
    }
    // Every path is writable and none is the input or another output, so
    // the set is written whole or not at all.
    let outputs: Vec<&Path> = std::iter::once(args.output.as_path())
        .chain(
            [
                &args.parts,
                &args.bricklink,
                &args.report,
                &args.instructions,
            ]
            .into_iter()
            .flatten()
            .map(|p| p.as_path()),
        )
        .collect();
    for (i, p) in outputs.iter().enumerate() {
        check_output(p, &[&args.input])?;
        if outputs[..i].contains(p) {
            return Err(CliError::file(
                p,
                "named for two outputs",
                "give each output its own file",
            ));
        }
    }
    Ok(format)
}

pub(super) fn build(args: &BuildArgs) -> Result<Outcome, CliError> {
    let format = check_outputs(args)?;
    let mut settings = args.overrides.settings()?;
    if let Some(labels) = &args.bricks {
        restrict_library(&mut settings, labels)?;
    }
    let mut app = headless_app(PipelineRequest {
        input: args.input.clone(),
        settings: settings.clone(),
    });
    // A spinner with the stage (and the layer, pass or round) that is
    // running; it ticks on its own, so it moves during long stages too. It
    // draws only on a terminal.
    let bar = ProgressBar::new_spinner().with_style(
        ProgressStyle::with_template("{spinner} {msg} {elapsed}").expect("valid template"),
    );
    bar.enable_steady_tick(std::time::Duration::from_millis(120));
    bar.set_message("load");
    run_to_end(&mut app, |world| {
        let state = *world.resource::<State<PipelineState>>().get();
        let message = match state {
            PipelineState::Optimize => {
                world
                    .get_resource::<CaClock>()
                    .map_or("optimize".into(), |c| {
                        format!(
                            "optimize: layer {} of {}",
                            (c.layer + 1).clamp(1, c.layers.max(1)),
                            c.layers
                        )
                    })
            }
            PipelineState::Refine => format!(
                "refine: {}",
                world.resource::<crate::refine::NextRefinePass>().0.name()
            ),
            PipelineState::Connect => format!(
                "connect: round {}",
                world.resource::<ConnectReport>().rounds + 1
            ),
            PipelineState::Stability => format!(
                "stability: repair {}",
                world.resource::<StabilityReport>().rounds + 1
            ),
            other => format!("{other:?}").to_lowercase(),
        };
        bar.set_message(message);
    })
    .map_err(CliError::Run)?;
    bar.finish_and_clear();

    let world = app.world_mut();
    // What the run built with: a voxel model in `Mixed` builds in bricks.
    let settings = world.resource::<PipelineRequest>().settings.clone();
    let plan = world
        .remove_resource::<BuildPlan>()
        .expect("a finished run has a plan");
    let data = world.resource::<VoxelData>().clone();
    let refine = world.resource::<RefineReport>().clone();
    let connect = world.resource::<ConnectReport>().clone();
    let stability = world.resource::<StabilityReport>().clone();
    let paint = world.resource::<PaintReport>().clone();
    let colors = world.resource::<VoxelColors>().clone();
    let mut times = world.resource::<RunTimes>().0.clone();
    let weights = settings.config.optimizer.weights;
    let stats = layout_stats(&plan.layout, &settings.library, &weights);
    let voxelized = data.voxelized.expect("voxelized");
    let preprocessed = data.preprocessed.expect("preprocessed");
    let model_voxels = preprocessed.hollow.count();
    let spec = voxelized.spec;
    let default_color = settings.config.instruct.default_color;
    let fidelity = color_fidelity(&plan.layout, &colors, &settings.full_palette, default_color);
    let shape_start = std::time::Instant::now();
    let shape = world.get_resource::<PaintSource>().and_then(|source| {
        let per_layer = settings.library.plates_per_layer();
        shape_of(&source.0, &spec, &plan.layout, per_layer)
    });
    times.record("shape", shape_start.elapsed());
    let prepared = Prepared {
        voxelized,
        preprocessed,
        colors,
        paint: paint.clone(),
        stats: data.stats,
        times: times.clone(),
    };

    // Everything is encoded first, then written: a failure to encode never
    // leaves some files written and others not.
    let title = args
        .input
        .file_stem()
        .map_or("model".into(), |s| s.to_string_lossy().to_string());
    let file_name = args
        .output
        .file_name()
        .map_or("model.ldr".into(), |s| s.to_string_lossy().to_string());
    let model = match format {
        ModelFormat::Ldraw => plan_to_ldraw(&plan, &settings, &title, &file_name, false),
        ModelFormat::MultiPartLdraw => plan_to_ldraw(&plan, &settings, &title, &file_name, true),
        ModelFormat::LayoutJson => layout_json(&plan.layout, &spec, &settings, &stats),
    };
    let parts = part_counts(
        &plan.layout,
        &settings.library,
        &settings.full_palette,
        default_color,
    );
    let mut files = OutputSet::default();
    files.add(&args.output, model.into_bytes());
    if let Some(p) = &args.parts {
        files.add(p, to_csv(&parts).into_bytes());
    }
    if let Some(p) = &args.bricklink {
        files.add(p, to_bricklink_xml(&parts).into_bytes());
    }
    if let Some(p) = &args.instructions {
        let start = std::time::Instant::now();
        let booklet = make_booklet(
            &plan,
            &settings.library,
            &settings.full_palette,
            default_color,
            &title,
        )
        .map_err(|source| CliError::Booklet {
            path: p.clone(),
            source,
        })?;
        files.add(p, to_html(&booklet).into_bytes());
        times.record("booklet", start.elapsed());
    }
    if let Some(p) = &args.report {
        let report = report_json(&ReportInput {
            input: &args.input,
            input_stats: &prepared.stats,
            plinth: prepared.preprocessed.plinth.as_ref(),
            settings: &settings,
            plan: &plan,
            stats: &stats,
            refine: &refine,
            connect: &connect,
            stability: &stability,
            paint: &paint,
            fidelity: &fidelity,
            shape: shape.as_ref(),
            model_voxels,
            times: &times,
        });
        let text = serde_json::to_string_pretty(&report).expect("report serializes");
        files.add(p, text.into_bytes());
    }
    let written: Vec<PathBuf> = files.paths().map(Path::to_path_buf).collect();
    let write_start = std::time::Instant::now();
    files.commit()?;
    times.record("write", write_start.elapsed());

    for w in &paint.warnings {
        super::warn_line!("warning: {w}");
    }
    say!("{}", super::voxelize::summary(&args.input, &prepared));
    say!("{}", stats.table(&weights));
    if fidelity.voxels > 0 {
        let used: Vec<String> = fidelity
            .bricks_per_color
            .iter()
            .map(|&(code, n)| format!("{n} {}", settings.full_palette.name_of(code)))
            .collect();
        say!(
            "colours: {}; CIEDE2000 to the model's colours over {} visible voxels: mean {:.1}, 95th percentile {:.1}",
            used.join(", "),
            fidelity.voxels,
            fidelity.mean_delta_e,
            fidelity.p95_delta_e
        );
    }
    if let Some(shape) = &shape {
        say!("{}", shape.summary());
    }
    say!(
        "{} bricks for {} voxels ({:.2} voxels per brick; {} added by refinement, {} hidden ones for bridging, {} under or over flaps that touch the rest only side by side)",
        stats.bricks,
        stats.voxels,
        stats.voxels as f64 / stats.bricks.max(1) as f64,
        refine.voxels_added.len(),
        connect.bridging_voxels.len(),
        connect.anchor_voxels.len(),
    );
    let sizes = plan.order.step_sizes();
    say!(
        "instructions: {} steps of {} bricks (median; {} to {}), {} subassemblies, {} bricks placed under one already there",
        sizes.steps,
        sizes.median,
        sizes.min,
        sizes.max,
        plan.order.subassemblies(),
        plan.order.placed_below.len()
    );
    if !plan.tipping_steps.is_empty() {
        let shown: Vec<String> = plan
            .tipping_steps
            .iter()
            .take(10)
            .map(|s| (s + 1).to_string())
            .collect();
        say!(
            "  {} steps would tip over on the table as they are built (step {}{}): hold the model until later steps balance it",
            plan.tipping_steps.len(),
            shown.join(", "),
            if plan.tipping_steps.len() > 10 {
                ", …"
            } else {
                ""
            }
        );
    }
    say!(
        "components: {} after the automaton, {} after refinement, {} after connecting ({} rounds{}); {} weak points",
        refine.components_before,
        connect.components_before,
        stats.components.count(),
        connect.rounds,
        match connect.recolored.len() {
            0 => String::new(),
            n => format!(
                ", {n} voxels in the colour of the part they join across a colour boundary, since no brick of their own colour joins them"
            ),
        },
        plan.diagnosis.weak_points.len()
    );
    if let Some(why) = stability.skipped {
        say!("stability: not analysed, {why}");
    }
    if let Some(a) = &stability.analysis {
        let (hidden, ground) = stability.added_voxels();
        say!(
            "stability: {}, {}{}; {} repairs ({} hidden voxels, {} support voxels to the table)",
            if a.stands { "stands" } else { "does not stand" },
            a.max_utilisation
                .map_or("no forces hold it".to_string(), |u| format!(
                    "the most loaded knob uses {} of its clutch",
                    a.exactness.percent(u)
                )),
            match stability.before {
                Some(b) if stability.rounds > 0 => format!(
                    " ({} before repair)",
                    b.max_utilisation
                        .map_or("no equilibrium".to_string(), |u| format!(
                            "{:.0}%",
                            u * 100.0
                        ))
                ),
                _ => String::new(),
            },
            stability.repairs.len(),
            hidden,
            ground
        );
    }
    say!("time: {} (total {:.1} ms)", times, times.total() * 1e3);
    for path in &written {
        say!("wrote {}", path.display());
    }
    say!("{}", plan.diagnosis.summary());
    if !plan.diagnosis.obstacles.is_empty() {
        say!(
            "  fix: the voxels themselves cannot be one piece; another --resolution or --up gives other voxels{}",
            if settings.config.connect.bridging {
                ""
            } else {
                ", and connect.bridging can hold parts up from inside the model"
            }
        );
    }
    Ok(if plan.diagnosis.buildable {
        Outcome::Success
    } else {
        Outcome::NotBuildable
    })
}

/// The layout document `build -o OUT.json` writes.
fn layout_json(
    layout: &Layout,
    spec: &GridSpec,
    settings: &Settings,
    stats: &LayoutStats,
) -> String {
    let bricks: Vec<serde_json::Value> = layout
        .bricks
        .iter()
        .map(|b| {
            let ty = settings
                .library
                .get(settings.library.find(b.dims).expect("library size"));
            serde_json::json!({
                "type": ty.label(),
                "part": ty.part,
                "pos": b.pos.to_array(),
                "dims": b.dims.to_array(),
                "color": match b.color {
                    BrickColor::Wildcard => serde_json::Value::from("wildcard"),
                    BrickColor::Ldraw(code) => serde_json::Value::from(code),
                },
            })
        })
        .collect();
    let doc = serde_json::json!({
        "grid": { "dims": spec.dims.to_array(), "origin": spec.origin.to_array(), "voxel_size": spec.voxel_size.to_array() },
        "library": settings.library.name,
        "plates_per_layer": settings.library.plates_per_layer(),
        "seed": settings.config.optimizer.seed,
        "components": stats.components.count(),
        "energy": stats.energy,
        "total_energy": stats.total_energy,
        "bricks": bricks,
    });
    serde_json::to_string(&doc).expect("layout serializes")
}
