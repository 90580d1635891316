//! Reading a glTF accessor ourselves, every field checked first: its type
//! and component type against what the attribute allows, its buffer view
//! and buffer in range, its stride no smaller than an element, and every
//! element inside the view. A hostile file gets an error naming the
//! accessor, never a panic in a reader that trusts it.

use gltf::json::accessor::{ComponentType, Type};
use gltf::json::validation::Checked;
use gltf::json::{self, Root};

/// What an attribute may be: the element types and component types the
/// glTF specification allows for it.
pub(super) struct Allowed {
    /// The attribute's name, for messages (`POSITION`, `indices`).
    pub name: &'static str,
    pub types: &'static [Type],
    pub components: &'static [ComponentType],
}

/// An accessor's elements, each component as a number: unsigned and signed
/// integers as they are, or mapped to 0..1 (-1..1) where the accessor is
/// normalized; floats as they are.
pub(super) struct Elements {
    pub width: usize,
    pub values: Vec<f64>,
}

impl Elements {
    /// Element `i`'s components.
    pub fn get(&self, i: usize) -> &[f64] {
        &self.values[i * self.width..(i + 1) * self.width]
    }

    /// How many elements there are.
    pub fn len(&self) -> usize {
        self.values.len() / self.width.max(1)
    }
}

fn type_name(t: Type) -> &'static str {
    match t {
        Type::Scalar => "SCALAR",
        Type::Vec2 => "VEC2",
        Type::Vec3 => "VEC3",
        Type::Vec4 => "VEC4",
        Type::Mat2 => "MAT2",
        Type::Mat3 => "MAT3",
        Type::Mat4 => "MAT4",
    }
}

fn component_name(c: ComponentType) -> &'static str {
    match c {
        ComponentType::I8 => "BYTE",
        ComponentType::U8 => "UNSIGNED_BYTE",
        ComponentType::I16 => "SHORT",
        ComponentType::U16 => "UNSIGNED_SHORT",
        ComponentType::U32 => "UNSIGNED_INT",
        ComponentType::F32 => "FLOAT",
    }
}

fn components_of(t: Type) -> usize {
    match t {
        Type::Scalar => 1,
        Type::Vec2 => 2,
        Type::Vec3 => 3,
        Type::Vec4 | Type::Mat2 => 4,
        Type::Mat3 => 9,
        Type::Mat4 => 16,
    }
}

fn size_of(c: ComponentType) -> usize {
    match c {
        ComponentType::I8 | ComponentType::U8 => 1,
        ComponentType::I16 | ComponentType::U16 => 2,
        ComponentType::U32 | ComponentType::F32 => 4,
    }
}

/// One component at the start of `b` (little-endian, as glTF stores it).
fn component(b: &[u8], c: ComponentType, normalized: bool) -> f64 {
    match (c, normalized) {
        (ComponentType::I8, false) => b[0] as i8 as f64,
        (ComponentType::I8, true) => (b[0] as i8 as f64 / 127.0).max(-1.0),
        (ComponentType::U8, false) => b[0] as f64,
        (ComponentType::U8, true) => b[0] as f64 / 255.0,
        (ComponentType::I16, n) => {
            let v = i16::from_le_bytes([b[0], b[1]]) as f64;
            if n { (v / 32767.0).max(-1.0) } else { v }
        }
        (ComponentType::U16, n) => {
            let v = u16::from_le_bytes([b[0], b[1]]) as f64;
            if n { v / 65535.0 } else { v }
        }
        (ComponentType::U32, n) => {
            let v = u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64;
            if n { v / u32::MAX as f64 } else { v }
        }
        (ComponentType::F32, _) => f32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
    }
}

/// Reads accessor `index` of `root` as `allowed` says it may be, from the
/// loaded `buffers`; the error says which accessor and what is wrong.
pub(super) fn read(
    root: &Root,
    buffers: &[Vec<u8>],
    index: json::Index<json::Accessor>,
    allowed: &Allowed,
) -> Result<Elements, String> {
    let name = allowed.name;
    let at = index.value();
    let accessor = root.get(index).ok_or_else(|| {
        format!(
            "{name} names accessor {at}, but the file has {}",
            root.accessors.len()
        )
    })?;
    let (Checked::Valid(ty), Checked::Valid(gc)) = (accessor.type_, accessor.component_type) else {
        return Err(format!(
            "accessor {at} ({name}) has an unknown type or component type"
        ));
    };
    let c = gc.0;
    if !allowed.types.contains(&ty) || !allowed.components.contains(&c) {
        let list = |names: Vec<&str>| names.join(" or ");
        return Err(format!(
            "{name} (accessor {at}) is {} of {}; glTF allows {} of {}",
            type_name(ty),
            component_name(c),
            list(allowed.types.iter().map(|&t| type_name(t)).collect()),
            list(
                allowed
                    .components
                    .iter()
                    .map(|&c| component_name(c))
                    .collect()
            ),
        ));
    }
    if accessor.sparse.is_some() {
        return Err(format!(
            "{name} (accessor {at}) is sparse, which is not read"
        ));
    }
    let view_index = accessor
        .buffer_view
        .ok_or_else(|| format!("{name} (accessor {at}) has no buffer view, so no data"))?;
    let view = root.get(view_index).ok_or_else(|| {
        format!(
            "accessor {at} names buffer view {}, but the file has {}",
            view_index.value(),
            root.buffer_views.len()
        )
    })?;
    let data = buffers.get(view.buffer.value()).ok_or_else(|| {
        format!(
            "buffer view {} names buffer {}, but the file has {}",
            view_index.value(),
            view.buffer.value(),
            buffers.len()
        )
    })?;
    let view_start = view.byte_offset.map_or(0, |o| o.0);
    let view_end = view_start.checked_add(view.byte_length.0);
    let Some(view_bytes) = view_end
        .filter(|&e| e <= data.len() as u64)
        .and_then(|e| data.get(view_start as usize..e as usize))
    else {
        return Err(format!(
            "buffer view {} (bytes {view_start} and {} more) does not fit in buffer {}, of {} bytes",
            view_index.value(),
            view.byte_length.0,
            view.buffer.value(),
            data.len()
        ));
    };
    let width = components_of(ty);
    let element = width * size_of(c);
    let stride = view.byte_stride.map_or(element, |s| s.0);
    if stride < element {
        return Err(format!(
            "buffer view {} has a byteStride of {stride}, less than accessor {at}'s element of {element} bytes",
            view_index.value()
        ));
    }
    let count = accessor.count.0;
    let offset = accessor.byte_offset.map_or(0, |o| o.0);
    let needed = match count {
        0 => Some(0),
        n => (n - 1)
            .checked_mul(stride as u64)
            .and_then(|b| b.checked_add(offset))
            .and_then(|b| b.checked_add(element as u64)),
    };
    if needed.is_none_or(|n| n > view_bytes.len() as u64) {
        return Err(format!(
            "accessor {at} ({name}) holds {count} elements of {element} bytes every {stride} from byte {offset}, more than its buffer view's {} bytes",
            view_bytes.len()
        ));
    }
    let size = size_of(c);
    let mut values = Vec::with_capacity(count as usize * width);
    for i in 0..count as usize {
        let start = offset as usize + i * stride;
        for k in 0..width {
            let b = &view_bytes[start + k * size..];
            values.push(component(b, c, accessor.normalized));
        }
    }
    Ok(Elements { width, values })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn components_read_little_endian_and_normalized() {
        assert_eq!(component(&[0xff], ComponentType::U8, true), 1.0);
        assert_eq!(component(&[0x80], ComponentType::I8, true), -1.0);
        assert_eq!(component(&[0x80], ComponentType::I8, false), -128.0);
        assert_eq!(component(&[0x34, 0x12], ComponentType::U16, false), 4660.0);
        assert_eq!(
            component(&1.5f32.to_le_bytes(), ComponentType::F32, false),
            1.5
        );
        assert_eq!(
            component(&7u32.to_le_bytes(), ComponentType::U32, false),
            7.0
        );
    }
}
