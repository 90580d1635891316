//! The models `legolizer analyze` reads: LDraw files (`.ldr`, or `.mpd`
//! with submodels) made of basic bricks and plates, and the layout JSON
//! `build -o OUT.json` writes; and the heat map it writes back as LDraw.

use super::body::{Body, PLATES_PER_BRICK};
use super::forces::over_capacity;
use crate::config::{BrickLibrary, Physics};
use crate::ldraw_format;
use bevy::platform::collections::{HashMap, HashSet};
use glam::{DMat3, DVec3, IVec3};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

const LDU_PER_STUD: f64 = ldraw_format::LDU_PER_STUD as f64;
const LDU_PER_PLATE: f64 = ldraw_format::LDU_PER_PLATE as f64;
/// Submodels nested deeper than this are taken for a cycle.
const MAX_DEPTH: usize = 32;
/// The largest model file read.
const MAX_MODEL_BYTES: u64 = 64 << 20;
/// The most parts a model may place, submodels counted as often as they
/// are placed: counted before any is placed, so a file of submodels that
/// each place the next twice is refused at once, not expanded.
const MAX_PLACEMENTS: u64 = 200_000;

/// A model to analyse: its bodies and the LDraw part of each.
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    /// The bricks and plates.
    pub bodies: Vec<Body>,
    /// Each body's LDraw part, for the heat map.
    pub parts: Vec<String>,
}

/// A model file that cannot be analysed, with the place and the fix.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}{}: {message}\n  fix: {fix}", file.display(), line.map(|l| format!(":{l}")).unwrap_or_default())]
pub struct ModelError {
    /// The file at fault.
    pub file: PathBuf,
    /// Its line, from 1; `None` when the fault is the whole file.
    pub line: Option<usize>,
    /// What is wrong there.
    pub message: String,
    /// What to change.
    pub fix: String,
}

impl ModelError {
    fn new(file: &Path, line: Option<usize>, message: String, fix: &str) -> Self {
        Self {
            file: file.to_path_buf(),
            line,
            message,
            fix: fix.to_string(),
        }
    }
}

/// The size of a part in its own frame: studs along x and z, plates high.
fn part_size(part: &str, library: &BrickLibrary, physics: &Physics) -> Option<(IVec3, f64)> {
    if let Some(id) = library.by_part(part) {
        let t = library.get(id);
        let size = IVec3::new(t.length as i32, t.plates as i32, t.width as i32);
        return Some((size, physics.grams(part, t.width * t.length, t.plates)));
    }
    physics
        .plates
        .iter()
        .find(|p| p.part == part)
        .map(|p| (IVec3::new(p.length as i32, 1, p.width as i32), p.grams))
}

/// Reads a model: `.ldr`/`.mpd`/`.dat` as LDraw, `.json` as a layout.
pub fn read_model(
    path: &Path,
    library: &BrickLibrary,
    physics: &Physics,
) -> Result<Model, ModelError> {
    let bytes = crate::bounded_file::read_bounded(path, MAX_MODEL_BYTES).map_err(|e| {
        ModelError::new(
            path,
            None,
            format!("the model {e}"),
            "check the path; analyze reads a regular .ldr, .mpd or the .json of build -o, of at most 64 MiB",
        )
    })?;
    // LDraw files from older tools are Latin-1; clients read them as such.
    let text = crate::bounded_file::text_or_latin1(bytes);
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let mut model = match ext.as_deref() {
        Some("json") => from_layout_json(path, &text, library, physics)?,
        Some("ldr" | "mpd" | "dat") => from_ldraw(path, &text, library, physics)?,
        _ => {
            return Err(ModelError::new(
                path,
                None,
                "unknown model type".into(),
                "analyze reads LDraw (.ldr, .mpd) and the layout .json of build -o",
            ));
        }
    };
    if model.bodies.is_empty() {
        return Err(ModelError::new(
            path,
            None,
            "the model has no bricks".into(),
            "give a model with at least one basic brick or plate",
        ));
    }
    check_overlaps(path, &model)?;
    // The lowest part stands on the table.
    let floor = model.bodies.iter().map(|b| b.min.y).min().unwrap_or(0);
    for b in &mut model.bodies {
        b.min.y -= floor;
    }
    Ok(model)
}

fn check_overlaps(path: &Path, model: &Model) -> Result<(), ModelError> {
    let mut seen = HashSet::new();
    for b in &model.bodies {
        for (x, z) in b.footprint() {
            for y in b.min.y..b.max().y {
                if !seen.insert(IVec3::new(x, y, z)) {
                    return Err(ModelError::new(
                        path,
                        None,
                        format!("two parts overlap at stud (x {x}, z {z}), plate {y}"),
                        "move one of them; parts must not share space",
                    ));
                }
            }
        }
    }
    Ok(())
}

/// One LDraw file or submodel: its type-1 lines with their line numbers.
struct Sub<'a> {
    lines: Vec<(usize, &'a str)>,
}

fn normal_name(name: &str) -> String {
    name.trim().replace('\\', "/").to_ascii_lowercase()
}

fn from_ldraw(
    path: &Path,
    text: &str,
    library: &BrickLibrary,
    physics: &Physics,
) -> Result<Model, ModelError> {
    let mut subs: HashMap<String, Sub> = HashMap::new();
    let mut order: Vec<String> = Vec::new();
    // The file lines belong to: the unnamed main model until the first
    // `0 FILE`, none between a `0 NOFILE` and the next `0 FILE`.
    let mut current = Some(String::new());
    for (n, line) in text.lines().enumerate() {
        let words: Vec<&str> = line.split_whitespace().collect();
        match words.as_slice() {
            ["0", "FILE", ..] => {
                let name = normal_name(line.trim_start()[1..].trim_start()[4..].trim());
                order.push(name.clone());
                subs.entry(name.clone())
                    .or_insert(Sub { lines: Vec::new() });
                current = Some(name);
            }
            ["0", "NOFILE", ..] => current = None,
            ["1", ..] => {
                let Some(name) = &current else { continue };
                if order.is_empty() {
                    order.push(name.clone());
                }
                subs.entry(name.clone())
                    .or_insert(Sub { lines: Vec::new() })
                    .lines
                    .push((n + 1, line));
            }
            _ => {}
        }
    }
    let (mut placed, mut parts) = (Vec::new(), Vec::new());
    if let Some(main) = order.first() {
        let ctx = Ctx {
            path,
            subs: &subs,
            library,
            physics,
        };
        let mut counted = HashMap::new();
        let placements = ctx.placements(main, 0, &mut counted)?;
        if placements > MAX_PLACEMENTS {
            return Err(ModelError::new(
                path,
                None,
                format!(
                    "the model places {} parts (submodels counted each time they are placed), over the limit of {MAX_PLACEMENTS}",
                    if placements == u64::MAX {
                        "more than 10^19".to_string()
                    } else {
                        placements.to_string()
                    }
                ),
                "analyze a model of fewer parts, or check that submodels do not place each other over and over",
            ));
        }
        ctx.place(
            main,
            DMat3::IDENTITY,
            DVec3::ZERO,
            0,
            &mut placed,
            &mut parts,
        )?;
    }
    Ok(Model {
        bodies: on_grid(path, &placed)?,
        parts,
    })
}

struct Ctx<'a> {
    path: &'a Path,
    subs: &'a HashMap<String, Sub<'a>>,
    library: &'a BrickLibrary,
    physics: &'a Physics,
}

impl Ctx<'_> {
    fn place(
        &self,
        name: &str,
        rot: DMat3,
        offset: DVec3,
        depth: usize,
        placed: &mut Vec<Placed>,
        parts: &mut Vec<String>,
    ) -> Result<(), ModelError> {
        let Some(sub) = self.subs.get(name) else {
            return Ok(());
        };
        for &(n, line) in &sub.lines {
            let err =
                |message: String, fix: &str| ModelError::new(self.path, Some(n), message, fix);
            let words: Vec<&str> = line.split_whitespace().collect();
            if words.len() < 15 {
                return Err(err(
                    "a type-1 line needs a colour, a position, nine matrix entries and a file"
                        .into(),
                    "see the LDraw file format: 1 colour x y z a b c d e f g h i file",
                ));
            }
            let mut v = [0.0f64; 12];
            for (slot, w) in v.iter_mut().zip(&words[2..14]) {
                *slot = w
                    .parse()
                    .ok()
                    .filter(|x: &f64| x.is_finite())
                    .ok_or_else(|| {
                        err(
                            format!("`{w}` is not a number"),
                            "write positions and matrix entries as decimal numbers",
                        )
                    })?;
            }
            let file = words[14..].join(" ");
            let local =
                DMat3::from_cols_array(&[v[3], v[6], v[9], v[4], v[7], v[10], v[5], v[8], v[11]]);
            let here = offset + rot * DVec3::new(v[0], v[1], v[2]);
            let turned = rot * local;
            let key = normal_name(&file);
            if self.subs.contains_key(&key) {
                if depth >= MAX_DEPTH {
                    return Err(err(
                        format!("submodel `{file}` nests more than {MAX_DEPTH} deep"),
                        "a submodel must not include itself",
                    ));
                }
                self.place(&key, turned, here, depth + 1, placed, parts)?;
                continue;
            }
            let part = key.trim_end_matches(".dat").to_string();
            let Some((size, grams)) = part_size(&part, self.library, self.physics) else {
                return Err(err(
                    format!("`{file}` is not a basic brick or plate this analysis knows"),
                    "use the bricks of the config's library and the plates of config/stability/stablelego.ron",
                ));
            };
            let (min, size) = box_at(size, turned, here).ok_or_else(|| {
                err(
                    format!("the part `{file}` is tilted, mirrored, scaled or sheared"),
                    "place parts upright, turned by quarter turns about the vertical",
                )
            })?;
            placed.push(Placed {
                min,
                size,
                grams,
                line: n,
            });
            parts.push(part);
        }
        Ok(())
    }

    /// How many parts submodel `name` places, its submodels counted each
    /// time they are placed (saturating), without placing any; `counted`
    /// remembers each submodel's count.
    fn placements(
        &self,
        name: &str,
        depth: usize,
        counted: &mut HashMap<String, u64>,
    ) -> Result<u64, ModelError> {
        if let Some(&n) = counted.get(name) {
            return Ok(n);
        }
        let Some(sub) = self.subs.get(name) else {
            return Ok(0);
        };
        let mut total: u64 = 0;
        for &(n, line) in &sub.lines {
            let key = normal_name(
                &line
                    .split_whitespace()
                    .skip(14)
                    .collect::<Vec<_>>()
                    .join(" "),
            );
            let here = if self.subs.contains_key(&key) {
                if depth >= MAX_DEPTH {
                    return Err(ModelError::new(
                        self.path,
                        Some(n),
                        format!("submodel `{key}` nests more than {MAX_DEPTH} deep"),
                        "a submodel must not include itself",
                    ));
                }
                self.placements(&key, depth + 1, counted)?
            } else {
                1
            };
            total = total.saturating_add(here);
        }
        counted.insert(name.to_string(), total);
        Ok(total)
    }
}

/// Where a part of `size` (its frame: length along x, origin at the top
/// centre, +y down) placed by `rot` and `at` in LDraw units lies: its
/// lowest corner in studs and plates, not yet on a grid, and its size.
fn box_at(size: IVec3, rot: DMat3, at: DVec3) -> Option<(DVec3, IVec3)> {
    // A quarter turn about the vertical: orthonormal (no scale, no shear),
    // not mirrored, the vertical kept, x taken to ±x or ±z.
    let orthonormal = (rot.transpose() * rot - DMat3::IDENTITY)
        .to_cols_array()
        .iter()
        .all(|e| e.abs() < 1e-6);
    let upright = orthonormal
        && (rot.y_axis - DVec3::Y).length() < 1e-6
        && (rot.determinant() - 1.0).abs() < 1e-6
        && [rot.x_axis.x, rot.x_axis.z]
            .iter()
            .all(|c| (c - c.round()).abs() < 1e-6);
    if !upright {
        return None;
    }
    let half = DVec3::new(size.x as f64, 0.0, size.z as f64) * LDU_PER_STUD / 2.0;
    let ext = (rot * half).abs();
    let footprint = IVec3::new(
        (2.0 * ext.x / LDU_PER_STUD).round() as i32,
        size.y,
        (2.0 * ext.z / LDU_PER_STUD).round() as i32,
    );
    let min = DVec3::new(
        (at.x - ext.x) / LDU_PER_STUD,
        -at.y / LDU_PER_PLATE - size.y as f64,
        // LDraw's z runs the other way from ours.
        -(at.z + ext.z) / LDU_PER_STUD,
    );
    Some((min, footprint))
}

/// A part placed but not yet on the grid, with its line.
struct Placed {
    min: DVec3,
    size: IVec3,
    grams: f64,
    line: usize,
}

/// Puts the parts on one stud grid: the first part's corner fixes where
/// the grid lines are (a file's origin may lie anywhere), every other
/// part must fall on them.
fn on_grid(path: &Path, placed: &[Placed]) -> Result<Vec<Body>, ModelError> {
    let Some(first) = placed.first() else {
        return Ok(Vec::new());
    };
    let offset = first.min - first.min.floor();
    placed
        .iter()
        .map(|p| {
            let v = p.min - offset;
            let r = v.round();
            if (v - r).abs().max_element() > 1e-3 || r.abs().max_element() > 1e6 {
                return Err(ModelError::new(
                    path,
                    Some(p.line),
                    "the part is off the stud grid of the first part (or a plate height off its layers)".into(),
                    "move it by whole studs (20 LDU) and plates (8 LDU) from the others",
                ));
            }
            Ok(Body {
                min: r.as_ivec3(),
                size: p.size,
                grams: p.grams,
            })
        })
        .collect()
}

fn from_layout_json(
    path: &Path,
    text: &str,
    library: &BrickLibrary,
    physics: &Physics,
) -> Result<Model, ModelError> {
    let doc: serde_json::Value = serde_json::from_str(text).map_err(|e| {
        ModelError::new(
            path,
            Some(e.line()),
            format!("not JSON: {e}"),
            "give the .json that build -o writes",
        )
    })?;
    let Some(bricks) = doc.get("bricks").and_then(|b| b.as_array()) else {
        return Err(ModelError::new(
            path,
            None,
            "no `bricks` list".into(),
            "give the .json that build -o writes",
        ));
    };
    let triple = |v: Option<&serde_json::Value>| -> Option<[i64; 3]> {
        let a = v?.as_array()?;
        (a.len() == 3)
            .then(|| Some([a[0].as_i64()?, a[1].as_i64()?, a[2].as_i64()?]))
            .flatten()
    };
    // Plates in a layer of the file's grid: 3 where its layers are bricks
    // (files from before plates say nothing).
    let per_layer = match doc.get("plates_per_layer").and_then(|p| p.as_i64()) {
        None => PLATES_PER_BRICK,
        Some(p @ (1 | 3)) => p as i32,
        Some(p) => {
            return Err(ModelError::new(
                path,
                None,
                format!("`plates_per_layer` is {p}, neither 1 nor 3"),
                "give the .json that build -o writes",
            ));
        }
    };
    let mut model = Model {
        bodies: Vec::new(),
        parts: Vec::new(),
    };
    for (i, b) in bricks.iter().enumerate() {
        let bad = |what: &str| {
            ModelError::new(
                path,
                None,
                format!("brick {} of `bricks`: {what}", i + 1),
                "give the .json that build -o writes (pos and dims are three whole numbers, dims positive)",
            )
        };
        let pos = triple(b.get("pos")).ok_or_else(|| bad("`pos` is not three whole numbers"))?;
        let dims = triple(b.get("dims"))
            .filter(|d| d.iter().all(|&v| (1..=64).contains(&v)))
            .ok_or_else(|| bad("`dims` is not three whole numbers from 1 to 64"))?;
        if pos.iter().any(|p| p.abs() > 1 << 20) {
            return Err(bad("`pos` is too far out"));
        }
        let d = glam::UVec3::new(dims[0] as u32, dims[1] as u32, dims[2] as u32);
        // The part the file names; a file without one, by its size in
        // this library.
        let part = match b.get("part").and_then(|p| p.as_str()) {
            Some(p) => p.to_string(),
            None => library
                .find(d)
                .filter(|_| per_layer == library.plates_per_layer() as i32)
                .map(|t| library.get(t).part.clone())
                .ok_or_else(|| {
                    bad(&format!(
                        "no brick of the library is {}x{}x{}",
                        d.x, d.z, d.y
                    ))
                })?,
        };
        let (size, grams) = part_size(&part, library, physics).ok_or_else(|| {
            bad(&format!(
                "part {part} is neither a brick of the library nor a plate"
            ))
        })?;
        let footprint = [d.x as i32, d.z as i32];
        let fits = size.y == d.y as i32 * per_layer
            && ([size.x, size.z] == footprint || [size.z, size.x] == footprint);
        if !fits {
            return Err(bad(&format!(
                "`dims` {}x{}x{} is not the size of part {part}",
                d.x, d.z, d.y
            )));
        }
        model.bodies.push(Body {
            min: IVec3::new(pos[0] as i32, pos[1] as i32 * per_layer, pos[2] as i32),
            size: IVec3::new(d.x as i32, d.y as i32 * per_layer, d.z as i32),
            grams,
        });
        model.parts.push(part);
    }
    Ok(model)
}

/// The heat-map colour of a share of capacity, as StableLego draws it:
/// black at none, red at all of it, white where a knob is over capacity
/// or a part cannot be held at all (`None`).
pub fn heat_color(share: Option<f64>) -> [u8; 3] {
    match share {
        Some(s) if !over_capacity(s) => [(s.clamp(0.0, 1.0) * 255.0).round() as u8, 0, 0],
        _ => [255, 255, 255],
    }
}

/// The heat map's LDraw colour of a share: LEGO's own colours from black
/// through dark brown and dark red to red in quarters of the capacity,
/// white past it or where nothing holds the part. Every LDraw program
/// shows these (LeoCAD ignores direct `0x2RRGGBB` colours).
pub fn heat_code(share: Option<f64>) -> u16 {
    match share {
        Some(s) if !over_capacity(s) => [0, 308, 320, 4][((s.max(0.0) * 4.0) as usize).min(3)],
        _ => 15,
    }
}

/// The model as LDraw, each part in its heat-map colour (`heat_code`).
pub fn heatmap_ldraw(
    model: &Model,
    shares: &[Option<f64>],
    title: &str,
    file_name: &str,
) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "0 {}", ldraw_format::one_line(title));
    let _ = writeln!(out, "0 Name: {}", ldraw_format::one_line(file_name));
    let _ = writeln!(
        out,
        "0 // Colour: each part's largest share of a contact point's clutch: black under 25%, dark brown under 50%, dark red under 75%, red up to 100%; white: over capacity or not held"
    );
    for (b, (part, share)) in model.bodies.iter().zip(model.parts.iter().zip(shares)) {
        let code = heat_code(*share);
        // Whole LDU; `+ 0.0` writes −0 as 0.
        let centre_x = (2 * b.min.x + b.size.x) as f64 * LDU_PER_STUD / 2.0 + 0.0;
        let centre_z = -((2 * b.min.z + b.size.z) as f64) * LDU_PER_STUD / 2.0 + 0.0;
        let top = -(b.max().y as f64) * LDU_PER_PLATE + 0.0;
        let rotation = if b.size.z > b.size.x {
            "0 0 1 0 1 0 -1 0 0"
        } else {
            "1 0 0 0 1 0 0 0 1"
        };
        let _ = writeln!(
            out,
            "1 {code} {centre_x} {top} {centre_z} {rotation} {part}.dat"
        );
    }
    out
}
