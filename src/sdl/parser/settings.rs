//! `global_settings { }`.

use super::*;

impl<'a> Parser<'a> {
    pub(super) fn parse_global_settings(&mut self) -> PResult<Vec<Spanned<GlobalSetting>>> {
        self.expect_punct('{', "after `global_settings`")?;
        let mut out = Vec::new();
        loop {
            let t = *self.peek()?;
            let Some(word) = self.peek_ident()? else {
                self.close_or_expected("global_settings", || expected(Role::GlobalSetting))?;
                return Ok(out);
            };
            let s = match word {
                "assumed_gamma" => {
                    self.next()?;
                    if self.peek_ident()? == Some("srgb") {
                        self.next()?;
                        GlobalSetting::AssumedGamma(-1.0)
                    } else {
                        let start = self.peek()?.span;
                        let g = self.parse_float()?;
                        if g <= 0.0 {
                            return Err(self.error(
                                start.to(self.last_span),
                                format!("assumed_gamma must be positive, found {g}"),
                                "must be > 0",
                            ));
                        }
                        GlobalSetting::AssumedGamma(g)
                    }
                }
                "ambient_light" => {
                    self.next()?;
                    GlobalSetting::AmbientLight(self.parse_rgb_or_float()?)
                }
                "max_trace_level" => {
                    self.next()?;
                    GlobalSetting::MaxTraceLevel(self.parse_float()?)
                }
                "adc_bailout" => {
                    self.next()?;
                    GlobalSetting::AdcBailout(self.parse_float()?)
                }
                "irid_wavelength" => {
                    self.next()?;
                    GlobalSetting::IridWavelength(self.parse_rgb_or_float()?)
                }
                "charset" => {
                    self.next()?;
                    let t = self.next()?;
                    self.utf8_strings = match t.kind {
                        TokenKind::Ident("ascii") => false,
                        TokenKind::Ident("utf8" | "sys") => true,
                        _ => return Err(self.expected(t, "ascii, utf8 or sys")),
                    };
                    continue;
                }
                "hf_gray_16" => {
                    // POV-Ray 3.7 reads it (with an optional on/off) and ignores it with
                    // a warning: grey output is chosen by `+FNg` / `Grayscale_Output`.
                    self.next()?;
                    self.allow_float(1.0)?;
                    self.warn(
                        t.span.to(self.last_span),
                        "`hf_gray_16` is ignored: since POV-Ray 3.7 grey output is an output option (`+FNg`, `Grayscale_Output=true`)",
                    );
                    continue;
                }
                "noise_generator" => {
                    self.next()?;
                    let start = self.peek()?.span;
                    let v = self.parse_float()?.trunc();
                    if !(1.0..=3.0).contains(&v) {
                        return Err(self.error(
                            start.to(self.last_span),
                            format!("noise_generator must be 1, 2 or 3, found {v}"),
                            "1, 2 or 3",
                        ));
                    }
                    self.pattern_settings.noise_generator =
                        crate::scene::noise::NoiseGenerator::from_number(v as i64)
                            .unwrap_or_default();
                    GlobalSetting::NoiseGenerator(v)
                }
                "number_of_waves" => {
                    self.next()?;
                    let start = self.peek()?.span;
                    let mut v = self.parse_float()?.trunc();
                    if v <= 0.0 {
                        // As POV-Ray's parser: a warning, and 1 wave.
                        self.warn(
                            start.to(self.last_span),
                            "number_of_waves must be greater than 0; changed to 1",
                        );
                        v = 1.0;
                    }
                    self.pattern_settings.waves = v.clamp(1.0, i32::MAX as f64) as u32;
                    GlobalSetting::NumberOfWaves(v)
                }
                _ => {
                    return Err(
                        self.expected(t, &format!("{} or `}}`", expected(Role::GlobalSetting)))
                    );
                }
            };
            out.push(Spanned::new(s, t.span.to(self.last_span)));
        }
    }
}
