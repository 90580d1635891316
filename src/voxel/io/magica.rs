//! MagicaVoxel `.vox` through dot_vox. MagicaVoxel is z-up; the grid is
//! y-up, so (x, y, z) in the file is (x, z, n_y − 1 − y) here: a rotation,
//! never a mirror.

use super::VoxelModel;
use crate::voxel::grid::{GridSpec, VoxelGrid};
use glam::UVec3;

pub fn parse(bytes: &[u8]) -> Result<VoxelModel, String> {
    let data = dot_vox::load_bytes(bytes).map_err(str::to_string)?;
    let model = data.models.first().ok_or("the file holds no model")?;
    let (sx, sy, sz) = (model.size.x, model.size.y, model.size.z);
    if sx == 0 || sy == 0 || sz == 0 {
        return Err(format!("model size {sx}x{sy}x{sz} has a zero side"));
    }
    let dims = UVec3::new(sx, sz, sy);
    let mut grid = VoxelGrid::new(dims);
    for v in &model.voxels {
        let (x, y, z) = (v.x as u32, v.y as u32, v.z as u32);
        if x >= sx || y >= sy || z >= sz {
            return Err(format!(
                "voxel ({x}, {y}, {z}) lies outside the model size {sx}x{sy}x{sz}"
            ));
        }
        grid.set(UVec3::new(x, z, sy - 1 - y), true);
    }
    Ok(VoxelModel {
        spec: GridSpec::unit(dims),
        grid,
    })
}

pub fn encode(model: &VoxelModel) -> Result<Vec<u8>, String> {
    let dims = model.grid.dims();
    if dims.max_element() > 256 {
        return Err(format!(
            "a {}x{}x{} grid does not fit MagicaVoxel's 256 per side",
            dims.x, dims.y, dims.z
        ));
    }
    let voxels = model
        .grid
        .occupied()
        .map(|c| dot_vox::Voxel {
            x: c.x as u8,
            y: (dims.z - 1 - c.z) as u8,
            z: c.y as u8,
            i: 0,
        })
        .collect();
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
        palette: dot_vox::DEFAULT_PALETTE.to_vec(),
        materials: Vec::new(),
        scenes: Vec::new(),
        layers: Vec::new(),
    };
    let mut out = Vec::new();
    data.write_vox(&mut out).map_err(|e| e.to_string())?;
    Ok(out)
}
