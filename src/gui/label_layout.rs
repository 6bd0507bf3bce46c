//! Where the 3D view's labels go on screen so that none overlaps another or leaves the view:
//! plain geometry, tested without a GPU or a font.
//!
//! Each label wants its text beside its point (above or below, to the right). Labels are
//! placed in order; one whose wanted place overlaps a label already placed (or would be cut by
//! the view's edge) tries the other side, then the left, then steps further up and down, and
//! takes the first free place; a label moved from its point gets a leader line back to it.

use eframe::egui::{pos2, vec2, Pos2, Rect, Vec2};

/// One label to place: its point on screen, its text's size, and the side it wants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LabelRequest {
    /// The labelled point, screen pixels.
    pub anchor: Pos2,
    /// The text's size, pixels.
    pub size: Vec2,
    /// Whether the text wants to sit below its point (else above).
    pub below: bool,
}

/// Where a label went.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlacedLabel {
    /// The text's rectangle, screen pixels.
    pub rect: Rect,
    /// Whether it left its wanted place (a leader line then joins it to its point).
    pub moved: bool,
}

/// Gap between the point and its text, and between two texts, pixels.
const GAP: f32 = 3.0;
/// How many text heights a label may step away from its point, up or down.
const MAX_STEPS: usize = 8;

/// Places every label inside `view` so that no two overlap, in the order given (the first keep
/// their wanted places). A label that finds no free place within [`MAX_STEPS`] takes its wanted
/// place (clamped into the view): a crowded view may overlap, it never drops a label.
pub fn place_labels(requests: &[LabelRequest], view: Rect) -> Vec<PlacedLabel> {
    let mut placed: Vec<PlacedLabel> = Vec::with_capacity(requests.len());
    for request in requests {
        let candidates = candidates(request);
        let wanted = clamp_into(candidates[0], view);
        let free = candidates.iter().map(|&r| clamp_into(r, view)).find(|r| {
            !placed
                .iter()
                .any(|p| p.rect.expand(GAP / 2.0).intersects(*r))
        });
        let rect = free.unwrap_or(wanted);
        placed.push(PlacedLabel {
            rect,
            moved: rect != candidates[0],
        });
    }
    placed
}

/// The places a label tries, the wanted one first.
fn candidates(request: &LabelRequest) -> Vec<Rect> {
    let LabelRequest {
        anchor,
        size,
        below,
    } = *request;
    let right = anchor.x + GAP + 1.0;
    let left = anchor.x - GAP - 1.0 - size.x;
    let above = anchor.y - GAP - size.y;
    let under = anchor.y + GAP;
    let (first, second) = if below {
        (under, above)
    } else {
        (above, under)
    };
    let mut out = vec![
        Rect::from_min_size(pos2(right, first), size),
        Rect::from_min_size(pos2(right, second), size),
        Rect::from_min_size(pos2(left, first), size),
        Rect::from_min_size(pos2(left, second), size),
    ];
    let step = size.y + GAP;
    for k in 1..=MAX_STEPS {
        let dy = k as f32 * step;
        for x in [right, left] {
            out.push(Rect::from_min_size(pos2(x, above - dy), size));
            out.push(Rect::from_min_size(pos2(x, under + dy), size));
        }
    }
    out
}

/// `r` moved (not shrunk) to lie inside `view` where it fits.
fn clamp_into(r: Rect, view: Rect) -> Rect {
    let dx = (view.min.x - r.min.x).max(0.0) + (view.max.x - r.max.x).min(0.0);
    let dy = (view.min.y - r.min.y).max(0.0) + (view.max.y - r.max.y).min(0.0);
    r.translate(vec2(dx, dy))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn request(x: f32, y: f32, w: f32) -> LabelRequest {
        LabelRequest {
            anchor: pos2(x, y),
            size: vec2(w, 14.0),
            below: false,
        }
    }

    #[test]
    fn clustered_labels_never_overlap_and_stay_in_the_view() {
        let view = Rect::from_min_size(pos2(0.0, 0.0), vec2(600.0, 300.0));
        // Five labels whose points nearly coincide (an axis, its gyro, the Earth rate...),
        // one at the top edge, one at the right edge.
        let requests = [
            request(300.0, 150.0, 80.0),
            request(302.0, 151.0, 60.0),
            request(299.0, 149.0, 120.0),
            request(305.0, 152.0, 50.0),
            request(301.0, 148.0, 90.0),
            request(100.0, 2.0, 110.0),
            request(598.0, 200.0, 70.0),
        ];
        let placed = place_labels(&requests, view);
        assert_eq!(placed.len(), requests.len());
        for (i, a) in placed.iter().enumerate() {
            assert!(
                view.contains_rect(a.rect),
                "label {i} leaves the view: {:?}",
                a.rect
            );
            for b in &placed[i + 1..] {
                assert!(
                    !a.rect.intersects(b.rect),
                    "{:?} overlaps {:?}",
                    a.rect,
                    b.rect
                );
            }
        }
        // The first keeps its wanted place; the crowded ones moved.
        assert!(!placed[0].moved);
        assert!(placed[1].moved && placed[2].moved);
    }

    #[test]
    fn a_lone_label_sits_where_it_wants() {
        let view = Rect::from_min_size(pos2(0.0, 0.0), vec2(600.0, 300.0));
        let placed = place_labels(&[request(200.0, 100.0, 40.0)], view);
        assert!(!placed[0].moved);
        assert!(placed[0].rect.min.x > 200.0 && placed[0].rect.max.y < 100.0);
    }
}
