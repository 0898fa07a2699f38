//! Text in pictures, from a font the renderer owns. plotters' own text looks
//! fonts up in a process-wide registry; drawing through a style of our own
//! keeps the font a plain value, so two renderers never share state.

use ab_glyph::{Font as _, FontArc, ScaleFont as _, point};
use plotters::element::{Drawable, PointCollection};
use plotters::prelude::*;
use plotters::style::text_anchor::Pos;
use plotters_backend::{
    BackendColor, BackendCoord, BackendTextStyle, DrawingErrorKind, FontFamily, FontTransform,
};

/// The bundled font (DejaVu Sans, see assets/DejaVuSans-LICENSE.txt).
static BUNDLED: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");

/// A font to draw with.
#[derive(Clone, Debug)]
pub(crate) struct Typeface {
    font: FontArc,
}

/// Bytes that are not a font.
#[derive(Debug, Clone, thiserror::Error)]
#[error("not a TrueType or OpenType font")]
pub(crate) struct BadFont;

impl Typeface {
    pub fn bundled() -> Result<Typeface, BadFont> {
        FontArc::try_from_slice(BUNDLED)
            .map(|font| Typeface { font })
            .map_err(|_| BadFont)
    }

    pub fn from_bytes(bytes: Vec<u8>) -> Result<Typeface, BadFont> {
        FontArc::try_from_vec(bytes)
            .map(|font| Typeface { font })
            .map_err(|_| BadFont)
    }

    /// Text of `size` pixels (ascent to descent), black, anchored at its
    /// top-left corner.
    pub fn style(&self, size: f64) -> Style<'_> {
        Style {
            face: self,
            size: size.max(1.0),
            colour: BLACK.to_rgba(),
            anchor: Pos::default(),
            upright: false,
        }
    }
}

/// How one piece of text is drawn.
#[derive(Clone, Copy)]
pub(crate) struct Style<'f> {
    face: &'f Typeface,
    size: f64,
    colour: RGBAColor,
    anchor: Pos,
    /// Turned a quarter turn anticlockwise (a vertical axis title).
    upright: bool,
}

impl<'f> Style<'f> {
    pub fn colour(self, c: impl Color) -> Style<'f> {
        Style {
            colour: c.to_rgba(),
            ..self
        }
    }

    pub fn anchor(self, anchor: Pos) -> Style<'f> {
        Style { anchor, ..self }
    }

    pub fn upright(self) -> Style<'f> {
        Style {
            upright: true,
            ..self
        }
    }

    /// Width and height in pixels, before any turn.
    pub fn extent(&self, text: &str) -> (i32, i32) {
        let font = self.face.font.as_scaled(self.size as f32);
        let mut x = 0.0f32;
        let mut prev = None;
        for c in text.chars() {
            let id = font.glyph_id(c);
            if let Some(p) = prev {
                x += font.kern(p, id);
            }
            x += font.h_advance(id);
            prev = Some(id);
        }
        (
            x.ceil() as i32,
            (font.ascent() - font.descent()).ceil() as i32,
        )
    }
}

/// Glyph drawing stopped by the backend.
#[derive(Debug, Clone, thiserror::Error)]
#[error("text drawing failed")]
pub(crate) struct TextError;

impl BackendTextStyle for Style<'_> {
    type FontError = TextError;

    fn color(&self) -> BackendColor {
        BackendColor {
            alpha: self.colour.3,
            rgb: (self.colour.0, self.colour.1, self.colour.2),
        }
    }

    fn size(&self) -> f64 {
        self.size
    }

    fn transform(&self) -> FontTransform {
        if self.upright {
            FontTransform::Rotate270
        } else {
            FontTransform::None
        }
    }

    fn anchor(&self) -> Pos {
        self.anchor
    }

    fn family(&self) -> FontFamily<'_> {
        FontFamily::SansSerif
    }

    fn layout_box(&self, text: &str) -> Result<((i32, i32), (i32, i32)), TextError> {
        Ok(((0, 0), self.extent(text)))
    }

    fn draw<E, F: FnMut(i32, i32, BackendColor) -> Result<(), E>>(
        &self,
        text: &str,
        (x0, y0): BackendCoord,
        mut draw: F,
    ) -> Result<Result<(), E>, TextError> {
        let font = self.face.font.as_scaled(self.size as f32);
        let colour = self.color();
        let mut x = 0.0f32;
        let mut prev = None;
        for c in text.chars() {
            let id = font.glyph_id(c);
            if let Some(p) = prev {
                x += font.kern(p, id);
            }
            prev = Some(id);
            let glyph = id.with_scale_and_position(font.scale(), point(x, font.ascent()));
            x += font.h_advance(id);
            let Some(outline) = font.outline_glyph(glyph) else {
                continue;
            };
            let min = outline.px_bounds().min;
            let mut pixels = Vec::new();
            outline.draw(|px, py, cover| pixels.push((px, py, cover)));
            for (px, py, cover) in pixels {
                let alpha = colour.alpha * f64::from(cover.clamp(0.0, 1.0));
                if alpha <= 0.0 {
                    continue;
                }
                let at = (x0 + min.x as i32 + px as i32, y0 + min.y as i32 + py as i32);
                if let Err(e) = draw(at.0, at.1, BackendColor { alpha, ..colour }) {
                    return Ok(Err(e));
                }
            }
        }
        Ok(Ok(()))
    }
}

/// A line of text at a point, shifted by a pixel offset: plotters' `Text`
/// element with our style.
pub(crate) struct Label<'f, C> {
    pub at: C,
    pub offset: (i32, i32),
    pub text: String,
    pub style: Style<'f>,
}

impl<'f, C> Label<'f, C> {
    pub fn new(at: C, text: impl Into<String>, style: Style<'f>) -> Label<'f, C> {
        Label {
            at,
            offset: (0, 0),
            text: text.into(),
            style,
        }
    }

    pub fn shifted(self, offset: (i32, i32)) -> Label<'f, C> {
        Label { offset, ..self }
    }
}

impl<'a, C: 'a> PointCollection<'a, C> for &'a Label<'_, C> {
    type Point = &'a C;
    type IntoIter = std::iter::Once<&'a C>;

    fn point_iter(self) -> Self::IntoIter {
        std::iter::once(&self.at)
    }
}

impl<DB: DrawingBackend, C> Drawable<DB> for Label<'_, C> {
    fn draw<I: Iterator<Item = BackendCoord>>(
        &self,
        mut points: I,
        backend: &mut DB,
        _: (u32, u32),
    ) -> Result<(), DrawingErrorKind<DB::ErrorType>> {
        match points.next() {
            Some((x, y)) => backend.draw_text(
                &self.text,
                &self.style,
                (x + self.offset.0, y + self.offset.1),
            ),
            None => Ok(()),
        }
    }
}
