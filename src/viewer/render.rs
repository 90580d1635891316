//! Drawing the bricks: one shared mesh per brick size and one material per
//! colour, so Bevy batches them; a brick gets its mesh once, when it is
//! spawned (every merge and split spawns new bricks), and only its material
//! changes with the colour mode.

use super::color_mode::{ColorMode, brick_rgb, component_rgb, index_rgb, jet};
use super::view::{ShownSlice, ViewSettings};
use crate::automaton::{CaConfig, Clusters};
use crate::brick::{
    ActiveLayer, BrickColor, BrickDims, BrickGrid, GridPos, MergeFails, Occupancy, Placed,
    VoxelColors, world_layout,
};
use crate::color::{delta_e, to_lab};
use crate::pipeline::PipelineRequest;
use crate::refine::risk;
use bevy::platform::collections::HashMap;
use bevy::prelude::*;

/// Shared meshes and materials.
#[derive(Resource, Default)]
pub struct BrickAssets {
    meshes: HashMap<UVec3, Handle<Mesh>>,
    materials: HashMap<[u8; 3], Handle<StandardMaterial>>,
}

impl BrickAssets {
    pub fn mesh(&mut self, dims: UVec3, aspect: f32, meshes: &mut Assets<Mesh>) -> Handle<Mesh> {
        self.meshes
            .entry(dims)
            .or_insert_with(|| {
                // A hair smaller than the cell, so neighbouring bricks show their seams.
                let size = Vec3::new(dims.x as f32, dims.y as f32 * aspect, dims.z as f32)
                    - Vec3::splat(0.06);
                meshes.add(Cuboid::from_size(size))
            })
            .clone()
    }

    pub fn material(
        &mut self,
        rgb: [u8; 3],
        materials: &mut Assets<StandardMaterial>,
    ) -> Handle<StandardMaterial> {
        self.materials
            .entry(rgb)
            .or_insert_with(|| {
                materials.add(StandardMaterial {
                    base_color: Color::srgb_u8(rgb[0], rgb[1], rgb[2]),
                    perceptual_roughness: 0.45,
                    ..default()
                })
            })
            .clone()
    }
}

/// Height of a voxel layer over its width in the view (a brick's or a
/// plate's).
pub fn aspect(request: &PipelineRequest) -> f32 {
    request.settings.config.grid.layer_height() as f32
}

/// World position of a brick's centre; the grid's origin is the world's.
pub fn brick_center(pos: IVec3, dims: UVec3, aspect: f32) -> Vec3 {
    let c = pos.as_vec3() + dims.as_vec3() * 0.5;
    Vec3::new(c.x, c.y * aspect, c.z)
}

pub(super) fn plugin(app: &mut App) {
    app.init_resource::<BrickAssets>()
        .init_resource::<ColorCache>()
        .add_systems(Update, (attach_meshes, recolor, apply_slice).chain());
}

fn attach_meshes(
    mut commands: Commands,
    placed: Query<(Entity, &GridPos, &BrickDims), Placed>,
    request: Res<PipelineRequest>,
    mut assets: ResMut<BrickAssets>,
    mut meshes: ResMut<Assets<Mesh>>,
    mut materials: ResMut<Assets<StandardMaterial>>,
) {
    let a = aspect(&request);
    let grey = assets.material([160, 165, 169], &mut materials);
    // `try_insert`: a connect round later this frame may already have
    // replaced the brick.
    for (e, pos, dims) in &placed {
        commands.entity(e).try_insert((
            Mesh3d(assets.mesh(dims.0, a, &mut meshes)),
            MeshMaterial3d(grey.clone()),
            Transform::from_translation(brick_center(pos.0, dims.0, a)),
            Visibility::Inherited,
        ));
    }
}

/// Colours that need the whole layout (components, risk), recomputed when
/// the bricks changed, at most a few times a second.
#[derive(Resource, Default)]
struct ColorCache {
    by_pivot: HashMap<IVec3, [u8; 3]>,
    mode: Option<ColorMode>,
    stale: bool,
    since: f32,
}

fn recolor(world: &mut World) {
    let mode = world.resource::<ViewSettings>().color_mode;
    let changed = world
        .query_filtered::<(), Placed>()
        .iter(world)
        .next()
        .is_some();
    let dt = world.resource::<Time>().delta_secs();
    let needs_layout = matches!(
        mode,
        ColorMode::Component
            | ColorMode::Risk
            | ColorMode::Source
            | ColorMode::ColorError
            | ColorMode::Stress
    );
    let refresh = {
        let mut cache = world.resource_mut::<ColorCache>();
        cache.stale |= changed;
        cache.since += dt;
        let due = cache.mode != Some(mode) || (cache.stale && cache.since > 0.2);
        if due {
            cache.mode = Some(mode);
            cache.stale = false;
            cache.since = 0.0;
        }
        due && needs_layout && world.contains_resource::<Occupancy>()
    };
    if refresh {
        let by_pivot = layout_colors(world, mode);
        world.resource_mut::<ColorCache>().by_pivot = by_pivot;
    }
    let settings = &world.resource::<PipelineRequest>().settings;
    let default_color = settings.config.instruct.default_color;
    let palette = settings.full_palette.clone();
    let limit = world
        .get_resource::<CaConfig>()
        .map_or(11, |c| c.optimizer.merge_fail_limit);
    let layers = world
        .get_resource::<Occupancy>()
        .map_or(1, |o| o.dims().y.max(1));
    let clusters: HashMap<Entity, usize> = world
        .get_resource::<Clusters>()
        .map(|c| c.0.numbered().collect())
        .unwrap_or_default();
    // Following the active layer, its bricks are tinted to stand out from
    // the finished layers below.
    let tint_active = world.resource::<ShownSlice>().followed.is_some();
    let mut wanted: Vec<(Entity, [u8; 3])> = Vec::new();
    {
        let by_pivot = std::mem::take(&mut world.resource_mut::<ColorCache>().by_pivot);
        let mut q = world.query::<(Entity, &GridPos, &BrickColor, &MergeFails, Has<ActiveLayer>)>();
        for (e, pos, color, fails, active) in q.iter(world) {
            let rgb = match mode {
                ColorMode::Brick => brick_rgb(*color, default_color, &palette),
                ColorMode::Failures => jet(fails.0 as f32 / (limit + 1) as f32),
                ColorMode::Layer => jet(pos.0.y as f32 / layers as f32),
                ColorMode::Clusters => clusters.get(&e).map_or([90, 90, 90], |&i| index_rgb(i)),
                ColorMode::Component
                | ColorMode::Risk
                | ColorMode::Source
                | ColorMode::ColorError
                | ColorMode::Stress => *by_pivot.get(&pos.0).unwrap_or(&[200, 200, 200]),
            };
            wanted.push((
                e,
                if tint_active && active {
                    tinted(rgb)
                } else {
                    rgb
                },
            ));
        }
        world.resource_mut::<ColorCache>().by_pivot = by_pivot;
    }
    world.resource_scope(|world, mut assets: Mut<BrickAssets>| {
        world.resource_scope(|world, mut materials: Mut<Assets<StandardMaterial>>| {
            for (e, rgb) in wanted {
                let handle = assets.material(rgb, &mut materials);
                if let Some(mut m) = world.get_mut::<MeshMaterial3d<StandardMaterial>>(e)
                    && m.0 != handle
                {
                    m.0 = handle;
                }
            }
        });
    });
}

/// A colour mixed a third of the way toward amber: the active layer's
/// bricks, still recognisable in any colour mode.
fn tinted(rgb: [u8; 3]) -> [u8; 3] {
    const AMBER: [u8; 3] = [255, 190, 40];
    std::array::from_fn(|i| ((rgb[i] as u32 * 2 + AMBER[i] as u32) / 3) as u8)
}

fn layout_colors(world: &mut World, mode: ColorMode) -> HashMap<IVec3, [u8; 3]> {
    let index = world_layout(world);
    let layout = index.layout();
    match mode {
        ColorMode::Stress => world
            .resource::<crate::stability::StabilityReport>()
            .brick_shares()
            .into_iter()
            .map(|(b, share)| (b.pos, crate::stability::ldraw_model::heat_color(share)))
            .collect(),
        ColorMode::Component => {
            let c = crate::connectivity::brick_components(&layout);
            layout
                .bricks
                .iter()
                .zip(&c.component_of)
                .map(|(b, &k)| (b.pos, component_rgb(k, c.count())))
                .collect()
        }
        ColorMode::Source | ColorMode::ColorError => {
            let colors = world.resource::<VoxelColors>();
            let settings = &world.resource::<PipelineRequest>().settings;
            let default = settings.config.instruct.default_color;
            layout
                .bricks
                .iter()
                .map(|b| {
                    let sources: Vec<[u8; 3]> =
                        b.cells().filter_map(|c| colors.source_at(c)).collect();
                    let rgb = if sources.is_empty() {
                        [120, 120, 120] // hidden or uncoloured: no colour to show
                    } else if mode == ColorMode::Source {
                        let n = sources.len() as u32;
                        let mean =
                            |i: usize| (sources.iter().map(|s| s[i] as u32).sum::<u32>() / n) as u8;
                        [mean(0), mean(1), mean(2)]
                    } else {
                        let own = brick_rgb(b.color, default, &settings.full_palette);
                        let worst = sources
                            .iter()
                            .map(|&s| delta_e(to_lab(s), to_lab(own)))
                            .fold(0.0f32, f32::max);
                        jet(worst / 20.0)
                    };
                    (b.pos, rgb)
                })
                .collect()
        }
        _ => {
            let library = world.resource::<PipelineRequest>().settings.library.clone();
            let risks: Vec<(IVec3, f64)> = index
                .keys()
                .map(|k| {
                    let b = index.brick(k);
                    (b.pos, risk(&index, &library, None, &b))
                })
                .collect();
            let max = risks.iter().map(|r| r.1).fold(1e-9, f64::max);
            risks
                .into_iter()
                .map(|(p, r)| (p, jet((r / max) as f32)))
                .collect()
        }
    }
}

fn apply_slice(
    view: Res<ViewSettings>,
    shown: Res<ShownSlice>,
    mut bricks: Query<(&GridPos, &BrickDims, &mut Visibility)>,
    plan: Option<Res<crate::instruct::BuildPlan>>,
) {
    // The build-order scrubber shows the bricks of steps up to the chosen one.
    let shown_by_plan: Option<bevy::platform::collections::HashSet<IVec3>> =
        match (&plan, view.build_step) {
            (Some(plan), Some(s)) => Some(
                plan.order
                    .steps
                    .iter()
                    .take(s + 1)
                    .flat_map(|st| st.bricks.iter().map(|&i| plan.layout.bricks[i].pos))
                    .collect(),
            ),
            _ => None,
        };
    for (pos, dims, mut vis) in &mut bricks {
        let top = pos.0.y + dims.0.y as i32 - 1;
        let mut show = shown.slice.shows(pos.0.y, top);
        if let Some(set) = &shown_by_plan {
            show &= set.contains(&pos.0);
        }
        if view.voxel_stage.is_some() {
            show = false;
        }
        let want = if show {
            Visibility::Inherited
        } else {
            Visibility::Hidden
        };
        if *vis != want {
            *vis = want;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_tint_keeps_a_colour_recognisable() {
        // Two thirds of the colour, one third amber.
        assert_eq!(tinted([0, 0, 0]), [85, 63, 13]);
        assert_eq!(tinted([255, 255, 255]), [255, 233, 183]);
        let (red, blue) = (tinted([200, 0, 0]), tinted([0, 0, 200]));
        assert!(red[0] > blue[0] && blue[2] > red[2]);
    }
}
