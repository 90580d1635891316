//! MagicaVoxel `.vox` through dot_vox. MagicaVoxel is z-up; the grid is
//! y-up, so (x, y, z) in the file is (x, z, n_y − 1 − y) here: a rotation,
//! never a mirror. Each voxel's colour is its palette entry, from the
//! file's own palette or MagicaVoxel's default one when it has none.

use super::{ReadError, VoxelModel};
use crate::voxel::budget::check_cells;
use crate::voxel::grid::{GridSpec, VoxelGrid};
use bevy::platform::collections::HashMap;
use glam::UVec3;

pub(super) fn parse(bytes: &[u8], max_cells: u64) -> Result<VoxelModel, ReadError> {
    check_chunks(bytes, max_cells)?;
    let data = dot_vox::load_bytes(bytes).map_err(str::to_string)?;
    let model = data.models.first().ok_or("the file holds no model")?;
    let (sx, sy, sz) = (model.size.x, model.size.y, model.size.z);
    if sx == 0 || sy == 0 || sz == 0 {
        return Err(format!("model size {sx}x{sy}x{sz} has a zero side").into());
    }
    let dims = UVec3::new(sx, sz, sy);
    let mut grid = VoxelGrid::new(dims);
    let mut colors = HashMap::new();
    for v in &model.voxels {
        let (x, y, z) = (v.x as u32, v.y as u32, v.z as u32);
        if x >= sx || y >= sy || z >= sz {
            return Err(format!(
                "voxel ({x}, {y}, {z}) lies outside the model size {sx}x{sy}x{sz}"
            )
            .into());
        }
        let cell = UVec3::new(x, z, sy - 1 - y);
        grid.set(cell, true);
        let c = data
            .palette
            .get(v.i as usize)
            .or_else(|| dot_vox::DEFAULT_PALETTE.get(v.i as usize))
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
