//! LDraw output. 20 LDU per stud, 24 LDU per brick height, −Y up, a part's
//! origin at the centre of its top face; parts lie along LDraw's X.
//!
//! The grid is y-up and right-handed; LDraw is −Y-up and also
//! right-handed, so grid (x, y, z) maps to (x, −y, −z): a half turn about
//! X. Mapping to (x, −y, z) would mirror the sculpture. The model stands on
//! y = 0 (its lowest layer is the grid's layer 0) and is centred on x and
//! z, so it opens in the middle of an editor's view.

use super::order::Step;
use crate::brick::{Brick, BrickColor, Layout};
use crate::config::BrickLibrary;
use crate::ldraw_format::{LDU_PER_PLATE, LDU_PER_STUD, one_line};
use glam::UVec3;
use std::fmt::Write;

/// The header lines and bricks of one model.
pub struct LdrawDoc<'a> {
    /// The model's title (the first line).
    pub title: &'a str,
    /// The `0 Name:` line.
    pub file_name: &'a str,
    /// The `0 Author:` line.
    pub author: &'a str,
    /// Lines after the header, written as `0 ` comments (buildability).
    pub notes: &'a [String],
    /// The LDraw colour of hidden bricks.
    pub default_color: u16,
}

/// The LDraw file of `layout`, a `0 STEP` after each step's bricks.
pub fn to_ldraw(doc: &LdrawDoc, layout: &Layout, steps: &[Step], library: &BrickLibrary) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "0 {}", one_line(doc.title));
    let _ = writeln!(out, "0 Name: {}", one_line(doc.file_name));
    let _ = writeln!(out, "0 Author: {}", one_line(doc.author));
    for note in doc.notes {
        let _ = writeln!(out, "0 // {}", one_line(note));
    }
    for (n, step) in steps.iter().enumerate() {
        if n > 0 {
            let _ = writeln!(out, "0 STEP");
        }
        for &i in &step.bricks {
            let _ = writeln!(
                out,
                "{}",
                part_line(&layout.bricks[i], layout.dims, library, doc.default_color)
            );
        }
    }
    out
}

/// A multi-part LDraw file (`.mpd`): the main model first, then one
/// submodel a subassembly, each a `0 FILE` of its own with its steps. The
/// step that attaches a subassembly places it with a type-1 line (colour
/// 16, the identity: its bricks keep the model's coordinates). Parts that
/// never attach are placed in a last step of the main model.
pub fn to_mpd(
    doc: &LdrawDoc,
    layout: &Layout,
    order: &super::order::BuildOrder,
    library: &BrickLibrary,
) -> String {
    let stem = doc
        .file_name
        .rsplit_once('.')
        .map_or(doc.file_name, |(s, _)| s);
    let sub_name = |a: usize| one_line(&format!("{stem}-part{a}.ldr")).replace(' ', "_");
    let reference = |a: usize| format!("1 16 0 0 0 1 0 0 0 1 0 0 0 1 {}", sub_name(a));
    let mut out = String::new();
    for (a, assembly) in order.assemblies.iter().enumerate() {
        let name = if a == 0 {
            one_line(doc.file_name).replace(' ', "_")
        } else {
            sub_name(a)
        };
        let _ = writeln!(out, "0 FILE {name}");
        if a == 0 {
            let _ = writeln!(out, "0 {}", one_line(doc.title));
        } else {
            let _ = writeln!(out, "0 {} — part {a}", one_line(doc.title));
        }
        let _ = writeln!(out, "0 Name: {name}");
        let _ = writeln!(out, "0 Author: {}", one_line(doc.author));
        if a == 0 {
            for note in doc.notes {
                let _ = writeln!(out, "0 // {}", one_line(note));
            }
        }
        for (n, &s) in assembly.steps.iter().enumerate() {
            if n > 0 {
                let _ = writeln!(out, "0 STEP");
            }
            let step = &order.steps[s];
            for &sub in &step.attaches {
                let _ = writeln!(out, "{}", reference(sub));
            }
            for &i in &step.bricks {
                let _ = writeln!(
                    out,
                    "{}",
                    part_line(&layout.bricks[i], layout.dims, library, doc.default_color)
                );
            }
        }
        if a == 0 {
            let loose: Vec<usize> = (1..order.assemblies.len())
                .filter(|&p| order.assemblies[p].attached_to.is_none())
                .collect();
            if !loose.is_empty() {
                if !assembly.steps.is_empty() {
                    let _ = writeln!(out, "0 STEP");
                }
                for p in loose {
                    let _ = writeln!(out, "{}", reference(p));
                }
            }
        }
        let _ = writeln!(out, "0 NOFILE");
    }
    out
}

/// The type-1 line of one brick of a grid of `dims` voxels.
pub fn part_line(b: &Brick, dims: UVec3, library: &BrickLibrary, default_color: u16) -> String {
    let ty = library.get(library.find(b.dims).expect("library size"));
    let color = match b.color {
        BrickColor::Ldraw(c) => c,
        BrickColor::Wildcard => default_color,
    };
    // Twice the centre, to stay in integers for odd footprints; the grid's
    // centre goes to x = z = 0.
    let x = LDU_PER_STUD * (2 * b.pos.x + b.dims.x as i32 - dims.x as i32) / 2;
    let z = -LDU_PER_STUD * (2 * b.pos.z + b.dims.z as i32 - dims.z as i32) / 2;
    let y = -LDU_PER_PLATE * library.plates_per_layer() as i32 * b.end().y;
    // Parts are modelled along X; one whose long side runs along the grid's
    // z turns a quarter about Y (which maps LDraw X to LDraw Z).
    let rotation = if b.dims.z > b.dims.x {
        "0 0 1 0 1 0 -1 0 0"
    } else {
        "1 0 0 0 1 0 0 0 1"
    };
    format!("1 {color} {x} {y} {z} {rotation} {}.dat", ty.part)
}

/// The LDraw file of a finished plan, titled after the model, with the
/// buildability lines in its header: flat (`.ldr`, every step in order,
/// each subassembly's before the step that attaches it) or multi-part
/// (`.mpd`, one submodel a subassembly).
pub fn plan_to_ldraw(
    plan: &super::BuildPlan,
    settings: &crate::config::Settings,
    model_stem: &str,
    file_name: &str,
    multi_part: bool,
) -> String {
    let notes = plan.diagnosis.header_notes();
    let doc = LdrawDoc {
        title: &format!("{model_stem} — legolized"),
        file_name,
        author: &settings.config.instruct.author,
        notes: &notes,
        default_color: settings.config.instruct.default_color,
    };
    if multi_part {
        to_mpd(&doc, &plan.layout, &plan.order, &settings.library)
    } else {
        to_ldraw(&doc, &plan.layout, &plan.order.steps, &settings.library)
    }
}
