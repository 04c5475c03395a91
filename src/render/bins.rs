//! Which polygons each band of scanlines draws, found per chunk of the geometry pass while
//! its polygons are made (in parallel, with each polygon's vertex heights at hand), rather
//! than in one pass over every polygon of the frame between the geometry and the bands.
//!
//! In: the frame's [`Banding`] (rows a band, bands), and one chunk's polygons' smallest and
//! largest vertex y, in drawing order. Out: [`Bins`]: per band the chunk's polygons whose rows
//! can meet the band's, in drawing order (a counting sort). A band draws chunk after chunk,
//! each chunk's bin in order: the polygons in the frame's order, whatever the bands.

/// How the frame is cut into bands: `rows` rows a band, `bands` bands (the last may be
/// shorter).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Banding {
    pub rows: u32,
    pub bands: u32,
}

impl Banding {
    /// Bands of `rows` rows over a target `height` rows tall (`1 ≤ rows`).
    pub fn new(rows: u32, height: u32) -> Self {
        Banding {
            rows,
            bands: height.div_ceil(rows),
        }
    }

    /// The first and last band of the rows whose centres `y + ½` lie within `y_min..=y_max`
    /// (pixels), with a margin for the rasterizer's snapping of vertices to 1/256 pixel (a
    /// superset is harmless: the rasterizer draws only the band's rows). A truncating cast:
    /// the floor for `y ≥ 0`, band 0 for `y < 0` and NaN.
    #[inline(always)]
    pub fn range(self, y_min: f64, y_max: f64) -> (u32, u32) {
        const MARGIN: f64 = 1.0 / 64.0;
        let band = |y: f64| ((y / f64::from(self.rows)) as u32).min(self.bands - 1);
        (band(y_min - 0.5 - MARGIN), band(y_max - 0.5 + MARGIN))
    }
}

/// One chunk's polygons by band: band `b`'s are `polygons[starts[b]..starts[b + 1]]`,
/// indices into the chunk's polygons, in order.
#[derive(Clone, Debug, Default)]
pub(crate) struct Bins {
    starts: Vec<u32>,
    polygons: Vec<u32>,
}

impl Bins {
    /// The bins of polygons whose bands are `ranges` (first and last band each, in order).
    pub fn new(banding: Banding, ranges: &[(u32, u32)]) -> Self {
        let bands = banding.bands as usize;
        let mut starts = vec![0u32; bands + 1];
        for &(first, last) in ranges {
            for b in first..=last {
                starts[b as usize + 1] += 1;
            }
        }
        for b in 0..bands {
            starts[b + 1] += starts[b];
        }
        let mut next = starts.clone();
        let mut polygons = vec![0; starts[bands] as usize];
        for (i, &(first, last)) in ranges.iter().enumerate() {
            for b in first..=last {
                polygons[next[b as usize] as usize] = i as u32;
                next[b as usize] += 1;
            }
        }
        Bins { starts, polygons }
    }

    /// Band `band`'s polygons (none past the last band).
    pub fn of(&self, band: usize) -> &[u32] {
        match (self.starts.get(band), self.starts.get(band + 1)) {
            (Some(&start), Some(&end)) => &self.polygons[start as usize..end as usize],
            _ => &[],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every polygon is in exactly the bins of the bands from its first to its last, in
    /// order; a polygon above the frame goes to band 0, one below it to the last band.
    #[test]
    fn each_polygon_is_binned_to_its_bands_in_drawing_order() {
        let banding = Banding::new(10, 35);
        assert_eq!(banding.bands, 4);
        let ranges = [(0, 0), (1, 3), (2, 2), (0, 3), (3, 3)];
        let bins = Bins::new(banding, &ranges);
        assert_eq!(bins.of(0), &[0, 3]);
        assert_eq!(bins.of(1), &[1, 3]);
        assert_eq!(bins.of(2), &[1, 2, 3]);
        assert_eq!(bins.of(3), &[1, 3, 4]);
        assert_eq!(bins.of(4), &[] as &[u32]);
        assert_eq!(Bins::default().of(0), &[] as &[u32]);
        // rows 0..10 are band 0: centres 0.5..9.5; a vertex at 10.4 can reach row 10's centre
        // only after snapping by less than the margin, so it stays in band 0 (10.5 - 0.5 = 10
        // is band 1's first centre line)
        assert_eq!(banding.range(2.0, 10.4), (0, 0));
        assert_eq!(banding.range(2.0, 10.5), (0, 1));
        assert_eq!(banding.range(-50.0, -20.0), (0, 0));
        assert_eq!(banding.range(f64::NAN, 400.0), (0, 3));
    }
}
