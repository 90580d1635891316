//! The picture booklet: a cover with the finished model and its parts,
//! then a page a step with the model so far, the step's new bricks
//! outlined and the rest faded, and the step's parts. Every picture comes
//! from the project's own isometric rasterizer (tiny-skia fills, no GPU,
//! window or external program); the HTML embeds them as PNG.

mod html;
mod painter;
mod picture;
mod projection;

pub use html::to_html;
pub use picture::{OUTLINE, Picture};
pub use projection::{Projection, layer_height};

use super::BuildPlan;
use crate::brick::{Brick, BrickColor, Layout};
use crate::color::LegoPalette;
use crate::config::BrickLibrary;
use glam::{IVec3, UVec3, Vec2};
use painter::{IdCanvas, IdImage, MAX_BRICKS, draw_ids};
use picture::{Look, compose};
use std::collections::BTreeMap;
use thiserror::Error;

/// Why there is no booklet.
#[derive(Debug, Error)]
pub enum BookletError {
    /// The model has more bricks than the pictures can tell apart.
    #[error(
        "{bricks} bricks are more than a booklet's pictures can tell apart ({MAX_BRICKS})\n  fix: build at a lower --resolution"
    )]
    TooManyBricks {
        /// Bricks in the model.
        bricks: usize,
    },
}

/// The largest picture of the model, in pixels, and the most pixels a stud
/// gets (so a small model is not drawn huge).
const MODEL_WIDTH: f32 = 720.0;
const MODEL_HEIGHT: f32 = 600.0;
const MAX_STUD_PX: f32 = 36.0;
/// A part's picture: pixels a stud.
const PART_STUD_PX: f32 = 16.0;
/// Blank pixels around a picture.
const MARGIN: f32 = 6.0;
/// Steps of the model coloured and encoded together, one batch over the
/// cores.
const COMPOSE_BATCH: usize = 16;

/// One kind of part in one colour, with its picture.
#[derive(Debug, Clone)]
pub struct PartPicture {
    /// LDraw part number, e.g. `3001`.
    pub part: String,
    /// The part's name, e.g. "Brick 2 x 4".
    pub name: String,
    /// Its colour's name.
    pub color_name: String,
    /// A plate, not a brick.
    pub plate: bool,
    /// One brick of it, drawn alone.
    pub picture: Picture,
}

/// A page of the booklet for one step.
#[derive(Debug, Clone)]
pub struct StepPage {
    /// Index into the plan's steps.
    pub step: usize,
    /// The assembly the step builds (0 is the main model).
    pub assembly: usize,
    /// The layers the step's bricks lie in (voxel y), from 0 at the
    /// bottom: one, or two adjacent ones.
    pub layer: i32,
    /// The highest of them.
    pub top_layer: i32,
    /// Bricks the picture outlines: the step's own and those of the
    /// subassemblies it attaches.
    pub new_bricks: Vec<usize>,
    /// Subassemblies the step attaches.
    pub attaches: Vec<usize>,
    /// Whether the step's bricks go in under bricks already there.
    pub placed_below: bool,
    /// The step's own bricks by part (index into `Booklet::parts`), with
    /// counts.
    pub parts: Vec<(usize, usize)>,
    /// The model so far, the step's bricks outlined.
    pub picture: Picture,
    /// When what stands on the table after this step would tip over on
    /// its own: the step after which it balances again (`None`: only the
    /// finished model, or never).
    pub hold_until: Option<Option<usize>>,
}

/// The whole booklet, before it is written as HTML.
#[derive(Debug, Clone)]
pub struct Booklet {
    /// The model's title, from its file name.
    pub title: String,
    /// The finished model.
    pub cover: Picture,
    /// Every part and colour the model uses, with its count.
    pub parts: Vec<(PartPicture, usize)>,
    /// A page a step, in building order.
    pub pages: Vec<StepPage>,
    /// The assemblies' names, by index: the model, subassemblies, parts.
    pub assemblies: Vec<String>,
    /// Whether it builds and stands.
    pub builds: bool,
    /// The verdict in words: the headline, then every reason it does not
    /// build.
    pub verdict: Vec<String>,
}

/// Draws the booklet of a layout built in `order`. Steps are drawn in parallel; each picture
/// depends only on its step, so the bytes are the same every run.
pub fn make_booklet(
    plan: &BuildPlan,
    library: &BrickLibrary,
    palette: &LegoPalette,
    default_color: u16,
    title: &str,
) -> Result<Booklet, BookletError> {
    let (layout, order) = (&plan.layout, &plan.order);
    if layout.bricks.len() > MAX_BRICKS {
        return Err(BookletError::TooManyBricks {
            bricks: layout.bricks.len(),
        });
    }
    let code = |b: &Brick| match b.color {
        BrickColor::Ldraw(c) => c,
        BrickColor::Wildcard => default_color,
    };
    let rgb_of = |c: u16| palette.get(c).map_or([160, 165, 169], |c| c.rgb);
    let colors: Vec<[u8; 3]> = layout.bricks.iter().map(|b| rgb_of(code(b))).collect();
    let layer = layer_height(library.plates_per_layer());
    let frame = Frame::fit(layout, layer);

    // The parts, in library order then colour.
    let mut part_keys: BTreeMap<(u8, u16), usize> = BTreeMap::new();
    for b in &layout.bricks {
        let ty = library.find(b.dims).expect("library size");
        *part_keys.entry((ty, code(b))).or_default() += 1;
    }
    let part_index: BTreeMap<(u8, u16), usize> =
        part_keys.keys().enumerate().map(|(n, &k)| (k, n)).collect();
    let parts: Vec<(PartPicture, usize)> = part_keys
        .iter()
        .map(|(&(ty, color), &count)| {
            let t = library.get(ty);
            (
                PartPicture {
                    part: t.part.clone(),
                    name: t.name.clone(),
                    color_name: palette.name_of(color).to_string(),
                    plate: t.is_plate(),
                    picture: part_picture(t.length, t.height, t.width, layer, rgb_of(color)),
                },
                count,
            )
        })
        .collect();

    let all: Vec<usize> = (0..layout.bricks.len()).collect();
    let (cover_view, cover_ids) = frame.cover_view(layout, &all, &colors);
    let cover = compose(
        &cover_ids,
        None,
        frame.views[cover_view as usize],
        |i| colors[i],
        |_| Look::Full,
    );

    // What each step's picture shows: its assembly so far (kept for the
    // subassemblies' steps only; the model's are drawn on as they go).
    let mut built: Vec<Vec<usize>> = vec![Vec::new(); order.assemblies.len()];
    let mut jobs: Vec<(usize, Vec<usize>, Vec<usize>)> = Vec::with_capacity(order.steps.len());
    for (s, step) in order.steps.iter().enumerate() {
        let a = step.assembly;
        let mut new = step.bricks.clone();
        for &sub in &step.attaches {
            new.extend(std::mem::take(&mut built[sub]));
        }
        built[a].extend(&new);
        let drawn = if a == 0 { Vec::new() } else { built[a].clone() };
        jobs.push((s, drawn, new));
    }
    // The model's own steps go onto one canvas a view, each brick drawn
    // once; a subassembly's steps (few bricks) are drawn whole, in parallel.
    let mut pictures: Vec<Option<Picture>> = vec![None; jobs.len()];
    let subs: Vec<&(usize, Vec<usize>, Vec<usize>)> = jobs
        .iter()
        .filter(|(s, _, _)| order.steps[*s].assembly != 0)
        .collect();
    let drawn_whole = parallel_map(&subs, |(_, drawn, new)| {
        let is_new = marks(layout.bricks.len(), new);
        let view = frame.best_view(layout, drawn, &is_new);
        let ids = frame.ids(layout, drawn, view);
        frame.compose_step(layout, view, &ids, new, |i| colors[i], &is_new)
    });
    for ((s, _, _), picture) in subs.into_iter().zip(drawn_whole) {
        pictures[*s] = Some(picture);
    }
    let mut canvases = frame.canvases(layout);
    let mut pending: Vec<(usize, u8, IdImage)> = Vec::new();
    let main_steps: Vec<&(usize, Vec<usize>, Vec<usize>)> = jobs
        .iter()
        .filter(|(s, _, _)| order.steps[*s].assembly == 0)
        .collect();
    for (k, (s, _, new)) in main_steps.iter().enumerate() {
        let is_new = marks(layout.bricks.len(), new);
        std::thread::scope(|scope| {
            for canvas in canvases.iter_mut() {
                scope.spawn(|| canvas.add(layout, new));
            }
        });
        let view = best_of(canvases.iter().map(|c| new_pixels(c.raw(), &is_new)));
        pending.push((*s, view, canvases[view as usize].image()));
        // Pictures are coloured and encoded a batch at a time, in parallel.
        if pending.len() == COMPOSE_BATCH || k + 1 == main_steps.len() {
            let composed = parallel_map(&pending, |(s, view, ids)| {
                let new = &jobs[*s].2;
                let is_new = marks(layout.bricks.len(), new);
                frame.compose_step(layout, *view, ids, new, |i| colors[i], &is_new)
            });
            for ((s, _, _), picture) in pending.drain(..).zip(composed) {
                pictures[s] = Some(picture);
            }
        }
    }
    let pictures = pictures
        .into_iter()
        .map(|p| p.expect("every step is drawn"));
    let below: std::collections::HashSet<usize> = order.placed_below.iter().copied().collect();
    let pages =
        jobs.into_iter()
            .zip(pictures)
            .map(|((s, _, new), picture)| {
                let step = &order.steps[s];
                let mut counts: BTreeMap<usize, usize> = BTreeMap::new();
                for &i in &step.bricks {
                    let b = &layout.bricks[i];
                    let ty = library.find(b.dims).expect("library size");
                    *counts.entry(part_index[&(ty, code(b))]).or_default() += 1;
                }
                StepPage {
                    step: s,
                    assembly: step.assembly,
                    layer: step.layer,
                    top_layer: step.top_layer,
                    new_bricks: new,
                    attaches: step.attaches.clone(),
                    placed_below: step.bricks.iter().all(|i| below.contains(i)),
                    parts: counts.into_iter().collect(),
                    picture,
                    hold_until: plan.tipping_steps.contains(&s).then(|| {
                        (s + 1..order.steps.len()).find(|t| !plan.tipping_steps.contains(t))
                    }),
                }
            })
            .collect();
    let mut sub = 0;
    let mut loose = 0;
    let assemblies = order
        .assemblies
        .iter()
        .enumerate()
        .map(|(a, asm)| {
            if a == 0 {
                "the model".to_string()
            } else if asm.attached_to.is_some() {
                sub += 1;
                format!("subassembly {sub}")
            } else {
                loose += 1;
                format!("separate part {loose}")
            }
        })
        .collect();
    let d = &plan.diagnosis;
    let headline = if d.buildable {
        match &d.stability {
            Some(_) => "Builds and stands: one piece that stands on its own",
            None => "Builds: one piece (not weighed for standing)",
        }
    } else {
        "Does not build as it is"
    };
    let verdict = std::iter::once(headline.to_string())
        .chain(if d.buildable { Vec::new() } else { d.reasons() })
        .collect();
    Ok(Booklet {
        title: title.to_string(),
        cover,
        parts,
        pages,
        assemblies,
        builds: d.buildable,
        verdict,
    })
}

/// The size and scale every picture of the model shares, so the model
/// neither moves nor changes size from page to page.
struct Frame {
    width: u32,
    height: u32,
    /// The projection of each view.
    views: [Projection; 4],
}

impl Frame {
    fn fit(layout: &Layout, layer: f32) -> Frame {
        let lo = layout
            .bricks
            .iter()
            .map(|b| b.pos)
            .fold(IVec3::splat(i32::MAX), IVec3::min);
        let hi = layout
            .bricks
            .iter()
            .map(|b| b.end() + IVec3::Y)
            .fold(IVec3::splat(i32::MIN), IVec3::max);
        let (lo, hi) = if layout.bricks.is_empty() {
            (IVec3::ZERO, IVec3::ONE)
        } else {
            (lo, hi)
        };
        let extents: Vec<(Vec2, Vec2)> = (0..4u8)
            .map(|v| Projection::extent(v, layout.dims, layer, lo, hi))
            .collect();
        let size = extents
            .iter()
            .map(|(a, b)| *b - *a)
            .fold(Vec2::splat(1e-3), Vec2::max);
        let scale = (MODEL_WIDTH / size.x)
            .min(MODEL_HEIGHT / size.y)
            .min(MAX_STUD_PX);
        let width = (size.x * scale + 2.0 * MARGIN).ceil() as u32;
        let height = (size.y * scale + 2.0 * MARGIN).ceil() as u32;
        let views = std::array::from_fn(|v| {
            let (a, b) = extents[v];
            // The model's box centred in the picture.
            let centre = (a + b) * 0.5 * scale;
            Projection {
                view: v as u8,
                dims: layout.dims,
                layer,
                scale,
                origin: Vec2::new(width as f32, height as f32) * 0.5 - centre,
            }
        });
        Frame {
            width,
            height,
            views,
        }
    }

    /// The view that shows the most pixels of the new bricks (the first of
    /// equals).
    fn best_view(&self, layout: &Layout, drawn: &[usize], is_new: &[bool]) -> u8 {
        best_of((0..4u8).map(|v| new_pixels(self.ids(layout, drawn, v).raw(), is_new)))
    }

    /// The bricks `drawn` as view `view` shows them.
    fn ids(&self, layout: &Layout, drawn: &[usize], view: u8) -> IdImage {
        draw_ids(
            layout,
            drawn,
            &self.views[view as usize],
            self.width,
            self.height,
        )
    }

    /// The view the cover shows, its front: the one with the most colour
    /// detail (neighbouring pixels of bricks of two colours: a face's eyes
    /// and mouth, a shield's emblem), then the most of the model seen; the
    /// first of equals. With its image.
    fn cover_view(&self, layout: &Layout, all: &[usize], colors: &[[u8; 3]]) -> (u8, IdImage) {
        let scored: Vec<((usize, usize), IdImage)> = (0..4u8)
            .map(|v| {
                let ids = self.ids(layout, all, v);
                let brick = |id: u32| painter::decode(id).map(|(b, _)| b);
                let raw = ids.raw();
                let w = self.width as usize;
                let (mut edges, mut seen) = (0, 0);
                for (k, &id) in raw.iter().enumerate() {
                    let Some(b) = brick(id) else { continue };
                    seen += 1;
                    let right = (k % w + 1 < w).then(|| raw[k + 1]);
                    let down = raw.get(k + w).copied();
                    for n in [right, down].into_iter().flatten().filter_map(brick) {
                        edges += usize::from(colors[n] != colors[b]);
                    }
                }
                ((edges, seen), ids)
            })
            .collect();
        let best = (0..4).fold(0, |best, v| {
            if scored[v].0 > scored[best].0 {
                v
            } else {
                best
            }
        });
        let mut scored = scored;
        (best as u8, scored.swap_remove(best).1)
    }

    /// An empty canvas for each view.
    fn canvases(&self, layout: &Layout) -> [IdCanvas; 4] {
        std::array::from_fn(|v| IdCanvas::new(layout, self.views[v], self.width, self.height))
    }

    /// A step's picture from what its view shows (`ids`): the new bricks
    /// full and outlined, the rest faded.
    fn compose_step(
        &self,
        layout: &Layout,
        view: u8,
        ids: &IdImage,
        new: &[usize],
        color: impl Fn(usize) -> [u8; 3],
        is_new: &[bool],
    ) -> Picture {
        let projection = self.views[view as usize];
        let mask = draw_ids(layout, new, &projection, self.width, self.height);
        compose(ids, Some(&mask), projection, color, |i| {
            if is_new[i] { Look::Full } else { Look::Dimmed }
        })
    }
}

/// The pixels of `ids` that show a new brick.
fn new_pixels(ids: &[u32], is_new: &[bool]) -> usize {
    ids.iter()
        .filter(|&&id| painter::decode(id).is_some_and(|(b, _)| is_new[b]))
        .count()
}

/// Which view (in order) shows the most pixels of the new bricks, the
/// first of equals.
fn best_of(new_pixels: impl Iterator<Item = usize>) -> u8 {
    new_pixels
        .enumerate()
        .fold(
            (0, 0),
            |best, (v, n)| if n > best.1 { (v as u8, n) } else { best },
        )
        .0
}

/// A flag per brick of a layout of `bricks`, set for those in `set`.
fn marks(bricks: usize, set: &[usize]) -> Vec<bool> {
    let mut marked = vec![false; bricks];
    for &i in set {
        marked[i] = true;
    }
    marked
}

/// A part alone, long side across, at the parts' common scale.
fn part_picture(length: u32, height: u32, width: u32, layer: f32, rgb: [u8; 3]) -> Picture {
    let layout = Layout {
        dims: UVec3::new(length, height + 1, width),
        bricks: vec![Brick::wildcard([0, 0, 0], [length, height, width])],
    };
    let projection = Projection {
        view: 0,
        dims: layout.dims,
        layer,
        scale: PART_STUD_PX,
        origin: Vec2::ZERO,
    };
    let (a, b) = Projection::extent(0, layout.dims, layer, IVec3::ZERO, layout.dims.as_ivec3());
    let size = (b - a) * PART_STUD_PX + Vec2::splat(2.0 * MARGIN);
    let projection = Projection {
        origin: Vec2::splat(MARGIN) - a * PART_STUD_PX,
        ..projection
    };
    let ids = draw_ids(
        &layout,
        &[0],
        &projection,
        size.x.ceil() as u32,
        size.y.ceil() as u32,
    );
    compose(&ids, None, projection, |_| rgb, |_| Look::Full)
}

/// `f` over `items` on every core, in order. Thread t takes items t,
/// t + threads, ...: later steps draw more bricks, so each thread gets its
/// share of them.
fn parallel_map<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> R + Sync) -> Vec<R> {
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(items.len().max(1));
    let mut parts: Vec<std::vec::IntoIter<R>> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                let f = &f;
                scope.spawn(move || {
                    items
                        .iter()
                        .skip(t)
                        .step_by(threads)
                        .map(f)
                        .collect::<Vec<R>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("a picture thread").into_iter())
            .collect()
    });
    (0..items.len())
        .map(|k| parts[k % threads].next().expect("one result an item"))
        .collect()
}
