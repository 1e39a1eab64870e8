//! The tick entries: one navigation tick on the state's shape.

use super::*;
use crate::curve::{ClosedCurve, confinement_margin_m};
use crate::error::Error;
use crate::formation::{FormationParams, MAX_NEIGHBORS, formation_step_into};
use crate::gvf::DegenerateKind;
use crate::track::{StoredShape, Track, TrackStore};

impl State {
    /// One navigation tick on the state's shape: the formation step on the aircraft's phase, then
    /// the tracker on the commanded member. At the centre or without ground speed the output holds
    /// the safe command (wings level) and `degenerate` says why.
    pub fn step(&self, input: &TickInput) -> Result<Tracked<TickOutput>, Error> {
        let mut output = TickOutput::default();
        let degenerate = self.step_into(input, &mut output)?;
        Ok(Tracked { output, degenerate })
    }

    /// [`State::step`] writing its output into `output` (only on success; on an error `output` is
    /// left as it was), and returning whether it is the degenerate case's safe command.
    pub fn step_into(
        &self,
        input: &TickInput,
        output: &mut TickOutput,
    ) -> Result<Option<DegenerateKind>, Error> {
        // The plain tick reads no wind: the shape alone is decoded.
        let track = Track::from(self.shape()?);
        self.step_on(&track, input, output)
    }

    /// The wind-aware tick on circles: the circle of radius `S = r + u` is flown with its centre
    /// offset by `(|w| / v) S` across the wind of [`State::set_wind`]
    /// ([`crate::curve::WindCircleFamily`]), on which the phase (the polar angle about the input's
    /// centre, as in calm air) advances at nearly one rate all the way round, and neighbours are
    /// predicted at that rate's mean. Without a wind (none set, a bound of 0, an airspeed below
    /// 1 m/s) it is [`State::step`] exactly. Every aircraft of the formation must fly it, with
    /// (nearly) the same wind. Refused as [`State::step`], and [`Error::ShapeMismatch`] on a state
    /// flying ellipses.
    pub fn step_wind(&self, input: &TickInput) -> Result<Tracked<TickOutput>, Error> {
        let mut output = TickOutput::default();
        let degenerate = self.step_wind_into(input, &mut output)?;
        Ok(Tracked { output, degenerate })
    }

    /// [`State::step_wind`] writing its output into `output` (only on success).
    pub fn step_wind_into(
        &self,
        input: &TickInput,
        output: &mut TickOutput,
    ) -> Result<Option<DegenerateKind>, Error> {
        let track = self.flown()?.in_wind()?;
        self.step_on(&track, input, output)
    }

    /// 0 when the state is initialised and its shape's tag is `tag`, anything else otherwise: one
    /// value to test on the C tick's path ([`State::not_flying`] says why it is not 0).
    #[inline(always)]
    pub(crate) fn flying_bits(&self, tag: u32) -> u32 {
        (self.magic ^ STATE_MAGIC) | self.track.tag_bits(tag)
    }

    /// Why [`State::flying_bits`] is not 0 (asked only when it is not): uninitialised, else flying
    /// another shape (the other one, or a tag no setter writes).
    #[cold]
    #[inline(never)]
    pub(crate) fn not_flying(&self) -> Error {
        match self.check_initialized() {
            Err(error) => error,
            Ok(()) => Error::ShapeMismatch,
        }
    }

    /// What is flown, as stored (the C ticks decode the part they need: [`TrackStore::wind_of`]).
    #[inline(always)]
    pub(crate) fn track_store(&self) -> &TrackStore {
        &self.track
    }

    /// The C tick on the stored shape `C`, once [`State::flying_bits`] has said 0 for `C`'s tag:
    /// only that shape's code is linked.
    #[inline(always)]
    pub(crate) fn step_stored<C: StoredShape>(
        &self,
        input: &TickInput,
        output: &mut TickOutput,
    ) -> Result<Option<DegenerateKind>, Error> {
        self.step_on(C::stored(&self.track), input, output)
    }

    /// The tick on the members of `curve` about the input's centre: the phase, the tracker and the
    /// confinement of the size command come from `curve`, which is the state's shape (the
    /// prediction rate was set for it). The caller has checked that the state is initialised.
    ///
    /// The configuration is not validated in full again here: [`State::new`] and
    /// [`State::set_config`] accept only valid ones. Should a caller overwrite the plain-data state
    /// anyway, the two fields that shape the command without passing a finiteness check (the roll
    /// limit and the direction) are checked ([`Error::InvalidConfig`]), every division stays guarded
    /// and non-finite results are refused ([`Error::OutOfRange`]).
    #[inline(always)]
    pub(crate) fn step_on<C: ClosedCurve>(
        &self,
        curve: &C,
        input: &TickInput,
        output: &mut TickOutput,
    ) -> Result<Option<DegenerateKind>, Error> {
        let config = &self.config;
        let gains = config.command_gains()?;
        let kinematics = input.vehicle.validate()?;
        let center = center_of(input.center_east_m, input.center_north_m)?;
        let s = gains.direction.sign();

        let offset = kinematics.position - center;
        let theta_rad = curve.phase_rad(offset);
        // A NaN phase (only a state overwritten by hand gives one) must not leave the library, even
        // where no neighbour carries it into the size command; the circle's cannot be NaN.
        // (A table's infinities come back as pi: NaN is the one to test.)
        if !C::PHASE_ALWAYS_FINITE && theta_rad.is_nan() {
            return Err(Error::OutOfRange);
        }
        let speed_mps = kinematics.speed_mps();
        let phase_rate_rad_per_ms = curve.prediction_speed_mps(speed_mps) * self.phase_rate_per_mps;
        let params = FormationParams {
            s,
            gain_k: config.gain_k,
            timeout_ms: config.timeout_ms,
            phase_rate_rad_per_ms,
        };
        let mut errors_rad = [0.0; MAX_NEIGHBORS];
        let formation = formation_step_into(
            &self.table,
            theta_rad,
            &params,
            input.now_ms,
            &mut errors_rad,
        );

        // |e_ij| <= pi keeps |u| <= pi k N, so the size r + u stays in [r - pi k N, r + pi k N]; the
        // clamp only absorbs f32 rounding (a NaN u passes and is refused below).
        let mut u_m = formation.u_m;
        let margin_m = confinement_margin_m(config.gain_k, usize::from(formation.fresh_count));
        if u_m.abs() > margin_m {
            u_m = to_margin(u_m, margin_m);
        }
        let radius_command_m = config.radius_m + u_m;
        // A member too small to fly or not finite (only a state overwritten by hand can give one)
        // is refused here.
        let command = curve
            .track(offset, radius_command_m, &gains, &kinematics, speed_mps)
            .ok_or(Error::OutOfRange)?;
        let tracked = tracked_output(command)?;
        // Field by field: each piece is small enough to be copied inline (no memcpy call), and the
        // caller's `struct_size` is left as it was checked.
        output.gvf = tracked.output;
        output.radius_command_m = radius_command_m;
        output.formation_u_m = u_m;
        output.theta_rad = theta_rad;
        output.neighbor_error_rad = errors_rad;
        output.neighbor_fresh_mask = formation.fresh_mask;
        output.fresh_count = formation.fresh_count;
        output.neighbor_count = formation.neighbor_count;
        output.reserved = 0;
        Ok(tracked.degenerate)
    }
}
