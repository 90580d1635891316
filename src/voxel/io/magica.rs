//! MagicaVoxel `.vox` through dot_vox: every model of the scene, placed by
//! the transforms of its nTRN nodes (translation and the rotation byte) as
//! MagicaVoxel shows them, or the one model of a file without a scene
//! graph. MagicaVoxel is z-up; the grid is y-up, so (x, y, z) in the scene
//! is (x, z, −y) here: a rotation, never a mirror. Each voxel's colour is
//! its palette entry, from the file's own palette or MagicaVoxel's default
//! one when it has none.

use super::{ReadError, VoxelModel};
use crate::voxel::budget::check_cells;
use crate::voxel::grid::{GridSpec, VoxelGrid};
use bevy::platform::collections::HashMap;
use glam::{IVec3, UVec3};

pub(super) fn parse(
    bytes: &[u8],
    max_cells: u64,
    object: Option<&str>,
) -> Result<VoxelModel, ReadError> {
    check_chunks(bytes, max_cells)?;
    let data = dot_vox::load_bytes(bytes).map_err(str::to_string)?;
    if data.models.is_empty() {
        return Err("the file holds no model".into());
    }
    for (n, m) in data.models.iter().enumerate() {
        let (sx, sy, sz) = (m.size.x, m.size.y, m.size.z);
        if sx == 0 || sy == 0 || sz == 0 {
            return Err(format!("model {n} has size {sx}x{sy}x{sz}, with a zero side").into());
        }
        if let Some(v) = m
            .voxels
            .iter()
            .find(|v| v.x as u32 >= sx || v.y as u32 >= sy || v.z as u32 >= sz)
        {
            return Err(format!(
                "model {n}: voxel ({}, {}, {}) lies outside its size {sx}x{sy}x{sz}",
                v.x, v.y, v.z
            )
            .into());
        }
    }
    let placed = place_models(&data, object)?;
    // The scene's bounds, z-up, then the grid: x, z up, −y.
    let lo = placed.iter().fold(IVec3::MAX, |a, p| a.min(p.0));
    let hi = placed.iter().fold(IVec3::MIN, |a, p| a.max(p.0));
    let size = (hi - lo + IVec3::ONE).as_u64vec3();
    check_cells([size.x, size.z, size.y], max_cells)?;
    let dims = UVec3::new(size.x as u32, size.z as u32, size.y as u32);
    let mut grid = VoxelGrid::new(dims);
    let mut colors = HashMap::new();
    for (p, i) in placed {
        let d = p - lo;
        let cell = UVec3::new(d.x as u32, d.z as u32, (hi.y - p.y) as u32);
        grid.set(cell, true);
        let c = data
            .palette
            .get(i as usize)
            .or_else(|| dot_vox::DEFAULT_PALETTE.get(i as usize))
            .copied()
            .unwrap_or(dot_vox::Color {
                r: 255,
                g: 255,
                b: 255,
                a: 255,
            });
        colors.insert(cell, [c.r, c.g, c.b]);
    }
    Ok(VoxelModel {
        spec: GridSpec::unit(dims),
        grid,
        colors,
    })
}

/// Every voxel of the scene at its place (z-up scene coordinates) with its
/// palette index: the models under the scene graph's transforms, or the
/// first model where the file has no scene graph. With `object`, only the
/// models under a transform of that name.
fn place_models(
    data: &dot_vox::DotVoxData,
    object: Option<&str>,
) -> Result<Vec<(IVec3, u8)>, ReadError> {
    let mut out = Vec::new();
    if data.scenes.is_empty() {
        if let Some(name) = object {
            return Err(format!("the file has no scene graph, so no object named `{name}`").into());
        }
        for v in &data.models[0].voxels {
            out.push((IVec3::new(v.x as i32, v.y as i32, v.z as i32), v.i));
        }
        return Ok(out);
    }
    let mut walk = Walk {
        data,
        object,
        path: Vec::new(),
        out: &mut out,
        names: Vec::new(),
    };
    walk.node(0, IDENTITY, IVec3::ZERO, object.is_none())?;
    if let Some(name) = object
        && out.is_empty()
    {
        return Err(format!(
            "no object is named `{name}`; the scene names {}",
            walk_names(data).join(", ")
        )
        .into());
    }
    Ok(out)
}

/// The names of the scene's transforms.
fn walk_names(data: &dot_vox::DotVoxData) -> Vec<String> {
    data.scenes
        .iter()
        .filter_map(|n| match n {
            dot_vox::SceneNode::Transform { attributes, .. } => attributes.get("_name").cloned(),
            _ => None,
        })
        .collect()
}

struct Walk<'a> {
    data: &'a dot_vox::DotVoxData,
    object: Option<&'a str>,
    /// The nodes from the root to here, to refuse a cycle.
    path: Vec<u32>,
    out: &'a mut Vec<(IVec3, u8)>,
    names: Vec<String>,
}

impl Walk<'_> {
    fn node(&mut self, id: u32, rot: Rotation, at: IVec3, wanted: bool) -> Result<(), ReadError> {
        if self.path.contains(&id) {
            return Err(format!("the scene graph has a cycle through node {id}").into());
        }
        let node = self.data.scenes.get(id as usize).ok_or_else(|| {
            format!(
                "the scene graph names node {id}, but there are {}",
                self.data.scenes.len()
            )
        })?;
        self.path.push(id);
        match node {
            dot_vox::SceneNode::Transform {
                attributes,
                frames,
                child,
                ..
            } => {
                let name = attributes.get("_name");
                if let Some(n) = name {
                    self.names.push(n.clone());
                }
                let wanted = wanted || name.is_some_and(|n| Some(n.as_str()) == self.object);
                let frame = frames.first();
                let r = frame
                    .and_then(|f| f.attributes.get("_r"))
                    .and_then(|r| r.trim().parse::<u8>().ok())
                    .map_or(IDENTITY, rotation);
                let t = frame
                    .and_then(|f| f.position())
                    .map_or(IVec3::ZERO, |p| IVec3::new(p.x, p.y, p.z));
                self.node(*child, times(rot, r), at + apply(rot, t), wanted)?;
            }
            dot_vox::SceneNode::Group { children, .. } => {
                for &c in children {
                    self.node(c, rot, at, wanted)?;
                }
            }
            dot_vox::SceneNode::Shape { models, .. } => {
                for m in models {
                    let model = self.data.models.get(m.model_id as usize).ok_or_else(|| {
                        format!(
                            "shape node {id} names model {}, but there are {}",
                            m.model_id,
                            self.data.models.len()
                        )
                    })?;
                    if !wanted {
                        continue;
                    }
                    // A model is centred on its transform's translation.
                    let half = IVec3::new(
                        model.size.x as i32,
                        model.size.y as i32,
                        model.size.z as i32,
                    ) / 2;
                    for v in &model.voxels {
                        let local = IVec3::new(v.x as i32, v.y as i32, v.z as i32) - half;
                        self.out.push((at + apply(rot, local), v.i));
                    }
                }
            }
        }
        self.path.pop();
        Ok(())
    }
}

/// A rotation of the scene graph: rows of a signed permutation matrix.
type Rotation = [[i32; 3]; 3];

const IDENTITY: Rotation = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];

/// MagicaVoxel's rotation byte: bits 0–1 and 2–3 give the column of the
/// non-zero entry of the first and second rows (the third takes the one
/// left), bits 4, 5 and 6 make the rows' entries negative.
fn rotation(byte: u8) -> Rotation {
    let first = ((byte & 3) as usize).min(2);
    let second = (((byte >> 2) & 3) as usize).min(2);
    let third = (0..3).find(|c| *c != first && *c != second).unwrap_or(0);
    let sign = |bit: u8| if byte & (1 << bit) != 0 { -1 } else { 1 };
    let mut rows = [[0i32; 3]; 3];
    for (row, (col, bit)) in [(first, 4), (second, 5), (third, 6)]
        .into_iter()
        .enumerate()
    {
        rows[row][col] = sign(bit);
    }
    rows
}

fn apply(r: Rotation, v: IVec3) -> IVec3 {
    let row = |i: usize| r[i][0] * v.x + r[i][1] * v.y + r[i][2] * v.z;
    IVec3::new(row(0), row(1), row(2))
}

fn times(a: Rotation, b: Rotation) -> Rotation {
    let mut out = [[0i32; 3]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, cell) in row.iter_mut().enumerate() {
            *cell = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    out
}

/// Walks the file's chunks before any parser allocates for them: every
/// chunk must fit in its parent, every `SIZE` must pass the memory guard
/// and every `XYZI` must hold the voxels it counts. Counts are checked in
/// 64 bits, so none can wrap.
fn check_chunks(bytes: &[u8], max_cells: u64) -> Result<(), ReadError> {
    let word = |at: usize| -> Result<u32, ReadError> {
        bytes
            .get(at..at + 4)
            .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
            .ok_or_else(|| ReadError::from("the file ends inside a chunk header"))
    };
    if bytes.get(0..4) != Some(b"VOX ") {
        return Err("missing the `VOX ` magic".into());
    }
    // (start, end) of the chunk lists still to walk: first, MAIN alone.
    let mut lists = vec![(8usize, bytes.len())];
    while let Some((mut at, end)) = lists.pop() {
        while at < end {
            if at + 12 > end {
                return Err(format!("a chunk header at byte {at} runs past its parent").into());
            }
            let id = &bytes[at..at + 4];
            let content = word(at + 4)? as u64;
            let children = word(at + 8)? as u64;
            let body = at as u64 + 12;
            let stop = body + content + children;
            if stop > end as u64 {
                return Err(format!(
                    "chunk `{}` at byte {at} claims {} bytes, past the end of its parent at byte {end}",
                    String::from_utf8_lossy(id),
                    content + children
                )
                .into());
            }
            let body = body as usize;
            match id {
                b"SIZE" => {
                    if content < 12 {
                        return Err(format!("SIZE chunk at byte {at} is too short").into());
                    }
                    let size = [word(body)?, word(body + 4)?, word(body + 8)?];
                    if size.contains(&0) {
                        return Err(format!(
                            "model size {}x{}x{} has a zero side",
                            size[0], size[1], size[2]
                        )
                        .into());
                    }
                    check_cells(size.map(u64::from), max_cells)?;
                }
                b"XYZI" => {
                    let n = if content >= 4 {
                        word(body)? as u64
                    } else {
                        u64::MAX
                    };
                    if n.saturating_mul(4).saturating_add(4) > content {
                        return Err(format!(
                            "XYZI chunk at byte {at} counts {n} voxels in {content} bytes"
                        )
                        .into());
                    }
                }
                _ => {}
            }
            if children > 0 {
                lists.push((body + content as usize, stop as usize));
            }
            at = stop as usize;
        }
    }
    Ok(())
}

pub fn encode(model: &VoxelModel) -> Result<Vec<u8>, String> {
    let dims = model.grid.dims();
    if dims.max_element() > 256 {
        return Err(format!(
            "a {}x{}x{} grid does not fit MagicaVoxel's 256 per side",
            dims.x, dims.y, dims.z
        ));
    }
    // The model's colours become the file's palette (at most 255 of them;
    // beyond that the rest share the last entry).
    let mut palette: Vec<[u8; 3]> = Vec::new();
    let mut index_of = |rgb: [u8; 3]| -> u8 {
        match palette.iter().position(|&p| p == rgb) {
            Some(i) => i as u8,
            None if palette.len() < 255 => {
                palette.push(rgb);
                (palette.len() - 1) as u8
            }
            None => 254,
        }
    };
    let voxels = model
        .grid
        .occupied()
        .map(|c| dot_vox::Voxel {
            x: c.x as u8,
            y: (dims.z - 1 - c.z) as u8,
            z: c.y as u8,
            i: model.colors.get(&c).map_or(0, |&rgb| index_of(rgb)),
        })
        .collect();
    let palette = if model.colors.is_empty() {
        dot_vox::DEFAULT_PALETTE.to_vec()
    } else {
        let mut full: Vec<dot_vox::Color> = palette
            .iter()
            .map(|&[r, g, b]| dot_vox::Color { r, g, b, a: 255 })
            .collect();
        full.resize(
            256,
            dot_vox::Color {
                r: 0,
                g: 0,
                b: 0,
                a: 255,
            },
        );
        full
    };
    let data = dot_vox::DotVoxData {
        version: 150,
        index_map: Vec::new(),
        models: vec![dot_vox::Model {
            size: dot_vox::Size {
                x: dims.x,
                y: dims.z,
                z: dims.y,
            },
            voxels,
        }],
        palette,
        materials: Vec::new(),
        scenes: Vec::new(),
        layers: Vec::new(),
    };
    let mut out = Vec::new();
    data.write_vox(&mut out).map_err(|e| e.to_string())?;
    Ok(out)
}
