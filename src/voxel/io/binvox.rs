//! The binvox format: a text header, then run-length encoded bytes with x
//! slowest, then z, and y fastest. Non-cubic dims are written as they are.

use super::{ReadError, VoxelModel};
use crate::voxel::budget::check_cells;
use crate::voxel::grid::{GridSpec, VoxelGrid};
use glam::{DVec3, UVec3};

pub fn encode(model: &VoxelModel) -> Vec<u8> {
    let d = model.grid.dims();
    let spec = &model.spec;
    // binvox scales a unit cube; the longest side of the grid in model units.
    let scale = (d.as_dvec3() * spec.voxel_size).max_element();
    let mut out = format!(
        "#binvox 1\ndim {} {} {}\ntranslate {} {} {}\nscale {}\ndata\n",
        d.x, d.z, d.y, spec.origin.x, spec.origin.y, spec.origin.z, scale
    )
    .into_bytes();
    let mut run: Option<(u8, u8)> = None;
    for x in 0..d.x {
        for z in 0..d.z {
            for y in 0..d.y {
                let v = model.grid.get(UVec3::new(x, y, z)) as u8;
                run = match run {
                    Some((value, count)) if value == v && count < 255 => Some((value, count + 1)),
                    Some((value, count)) => {
                        out.extend_from_slice(&[value, count]);
                        Some((v, 1))
                    }
                    None => Some((v, 1)),
                };
            }
        }
    }
    if let Some((value, count)) = run {
        out.extend_from_slice(&[value, count]);
    }
    out
}

pub(super) fn parse(bytes: &[u8], max_cells: u64) -> Result<VoxelModel, ReadError> {
    let mut pos = 0;
    let mut next_line = || -> Result<String, String> {
        let end = bytes[pos..]
            .iter()
            .position(|&b| b == b'\n')
            .ok_or("the header ends before `data`")?;
        let line = String::from_utf8_lossy(&bytes[pos..pos + end])
            .trim()
            .to_string();
        pos += end + 1;
        Ok(line)
    };
    if !next_line()?.starts_with("#binvox") {
        return Err("missing the `#binvox` magic line".into());
    }
    let (mut dims, mut translate, mut scale) = (None, DVec3::ZERO, 1.0);
    loop {
        let line = next_line()?;
        let mut words = line.split_whitespace();
        match words.next() {
            Some("dim") => {
                let v: Vec<u32> = words
                    .map(|w| w.parse().map_err(|_| format!("bad dim `{w}`")))
                    .collect::<Result<_, _>>()?;
                if v.len() != 3 || v.contains(&0) {
                    return Err(format!("bad dim line `{line}`").into());
                }
                check_cells([v[0] as u64, v[1] as u64, v[2] as u64], max_cells)?;
                // Header order is depth (x), width (z), height (y).
                dims = Some(UVec3::new(v[0], v[2], v[1]));
            }
            Some("translate") => {
                let v: Vec<f64> = words
                    .map(|w| w.parse().map_err(|_| format!("bad translate `{w}`")))
                    .collect::<Result<_, _>>()?;
                if v.len() != 3 || v.iter().any(|t| !t.is_finite()) {
                    return Err(
                        format!("bad translate line `{line}`: give three finite numbers").into(),
                    );
                }
                translate = DVec3::new(v[0], v[1], v[2]);
            }
            Some("scale") => {
                scale = words
                    .next()
                    .and_then(|w| w.parse().ok())
                    .filter(|s: &f64| *s > 0.0 && s.is_finite())
                    .ok_or_else(|| format!("bad scale line `{line}`"))?;
            }
            Some("data") => break,
            _ => return Err(format!("unexpected header line `{line}`").into()),
        }
    }
    let dims = dims.ok_or("no `dim` line")?;
    let mut grid = VoxelGrid::new(dims);
    let total = grid.len();
    let mut n = 0usize;
    for pair in bytes[pos..].chunks(2) {
        let [value, count] = pair else {
            return Err("the data ends in the middle of a run".into());
        };
        if *value > 1 {
            return Err(format!("run value {value} is neither 0 nor 1").into());
        }
        for _ in 0..*count {
            if n >= total {
                return Err("more data than the dims hold".into());
            }
            if *value == 1 {
                let (x, rest) = (
                    n / (dims.z * dims.y) as usize,
                    n % (dims.z * dims.y) as usize,
                );
                let (z, y) = (rest / dims.y as usize, rest % dims.y as usize);
                grid.set(UVec3::new(x as u32, y as u32, z as u32), true);
            }
            n += 1;
        }
    }
    if n != total {
        return Err(format!("the data holds {n} voxels, the dims {total}").into());
    }
    let voxel_size = DVec3::splat(scale / dims.max_element() as f64);
    Ok(VoxelModel::uncolored(
        GridSpec {
            dims,
            origin: translate,
            voxel_size,
        },
        grid,
    ))
}
