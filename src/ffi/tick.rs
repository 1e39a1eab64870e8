//! The tick entries: `gvf_dcf_step`, `gvf_dcf_step_ellipse`, `gvf_dcf_step_wind`, and the tick structs' initialisers.

use super::*;
use crate::curve::EllipseFamily;
use crate::gvf::DegenerateKind;
use crate::track::StoredShape;

/// Initialises `input_out`: its `struct_size`, every value 0.
///
/// # Safety
/// `input_out` is NULL or points to writable memory for a `gvf_dcf_tick_input`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_tick_input_init(input_out: *mut TickInput) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { init(input_out) }
}

/// Initialises `output_out`: its `struct_size`, every value 0.
///
/// # Safety
/// `output_out` is NULL or points to writable memory for a `gvf_dcf_tick_output`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_tick_output_init(output_out: *mut TickOutput) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { init(output_out) }
}

/// One navigation tick of a state flying circles: the formation step on the aircraft's phase about
/// the centre, then the GVF tracker on the commanded circle. Writes `output_out` and returns
/// `GVF_DCF_STATUS_OK`, or `GVF_DCF_STATUS_DEGENERATE` with the safe command (wings level) at the
/// centre or without ground speed. Any other status writes nothing: keep the previous command
/// (`GVF_DCF_STATUS_SHAPE_MISMATCH`: the state flies ellipses, call `gvf_dcf_step_ellipse`).
///
/// # Safety
/// `state` and `input` are NULL or point to readable values; `output_out` is NULL or points to a
/// readable and writable `gvf_dcf_tick_output` whose `struct_size` is set, and overlaps neither.
#[unsafe(no_mangle)]
#[inline(never)]
pub unsafe extern "C" fn gvf_dcf_step(
    state: *const State,
    input: *const TickInput,
    output_out: *mut TickOutput,
) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { step_with::<CircleFamily, false>(state, input, output_out) }
}

/// One navigation tick of a state flying ellipses (`gvf_dcf_set_ellipse`): `gvf_dcf_step` on the
/// commanded ellipse, the phase being the share of its perimeter (it advances uniformly at constant
/// speed; scaled ellipses share it). `radius_command_m` is the commanded semi-axis `a + u` (the
/// other is `(b / a) (a + u)`). `GVF_DCF_STATUS_SHAPE_MISMATCH` on a state flying circles.
///
/// # Safety
/// As `gvf_dcf_step`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_step_ellipse(
    state: *const State,
    input: *const TickInput,
    output_out: *mut TickOutput,
) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { step_with::<EllipseFamily, false>(state, input, output_out) }
}

/// Why a tick was refused before it ran: a struct size, else the state (uninitialised, a tag no
/// setter writes, or flying the other shape).
#[cold]
#[inline(never)]
fn step_refusal(sizes_served: bool, state: &State) -> Error {
    if sizes_served {
        state.not_flying()
    } else {
        Error::StructSize
    }
}

/// `true` once a tick struct has an older version this library serves (while each has one
/// version, a tick whose sizes are not this version's is refused on the tick's own path).
const OLDER_TICK_SIZES_SERVED: bool = TickInput::FIRST_STRUCT_SIZE < TickInput::STRUCT_SIZE
    || TickOutput::FIRST_STRUCT_SIZE < TickOutput::STRUCT_SIZE;

/// What a tick flies once its checks passed: the stored shape `C`, or with `WIND` the stored wind's
/// circles (the wind tag decoded by the track; `Ok(None)`: no wind, the circle tick is flown).
#[inline(always)]
fn fly<C: StoredShape, const WIND: bool>(
    state: &State,
    input: &TickInput,
    out: &mut TickOutput,
) -> Result<Option<Option<DegenerateKind>>, Error> {
    if WIND {
        match state.track_store().wind_of()? {
            Some(family) => state.step_on(family, input, out).map(Some),
            None => Ok(None),
        }
    } else {
        state.step_stored::<C>(input, out).map(Some)
    }
}

/// The body of the tick functions, for the state's tick on the stored shape `C` (each function
/// links its shape's tick only). The sizes are read alone first; a whole input and output are
/// borrowed only when they are this version's.
///
/// # Safety
/// As `gvf_dcf_step`.
#[inline(always)]
unsafe fn step_with<C: StoredShape, const WIND: bool>(
    state: *const State,
    input: *const TickInput,
    output_out: *mut TickOutput,
) -> gvf_dcf_status {
    run(|| {
        check_pointers([
            Pointer::of(state),
            Pointer::of(input),
            Pointer::of(output_out.cast_const()),
        ])?;
        // SAFETY: checked non-NULL and aligned; the first four bytes of each versioned struct are
        // readable per the contract.
        let (in_size, out_size) = unsafe {
            (
                TickInput::stored_size(input),
                TickOutput::stored_size(output_out),
            )
        };
        // SAFETY: checked non-NULL and aligned; readable per the contract (plain data: every bit
        // pattern is a value).
        let state_ref = unsafe { &*state };
        // Both sizes, the state's magic number and its shape in one test: one branch on the
        // tick's path; anything else is worked out off it.
        let sizes = (in_size ^ TickInput::STRUCT_SIZE) | (out_size ^ TickOutput::STRUCT_SIZE);
        if sizes | state_ref.flying_bits(C::TAG) != 0 {
            if !OLDER_TICK_SIZES_SERVED {
                return Err(step_refusal(sizes == 0, state_ref).into());
            }
            // SAFETY: forwarded.
            return unsafe {
                step_other_sizes::<C, WIND>(
                    state_ref,
                    (state, input, output_out),
                    in_size,
                    out_size,
                )
            };
        }
        // SAFETY: both structs are this version's: whole ones are readable, and writable for the
        // output, not accessed elsewhere during the call. The output is written only on success,
        // in place, field by field: no copy of the whole output.
        let (input_ref, out) = unsafe { (&*input, &mut *output_out) };
        match fly::<C, WIND>(state_ref, input_ref, out)? {
            Some(degenerate) => Ok(status_of_tracked(degenerate)),
            // No wind: the circle tick itself, called (it is out of line), so that its code is
            // linked once in a firmware that flies both.
            // SAFETY: the pointers were checked above; forwarded from the contract.
            None => Ok(unsafe { gvf_dcf_step(state, input, output_out) }),
        }
    })
}

/// The tick whose sizes are not both this version's, or whose state does not fly `C`: refused,
/// or for sizes of older versions, flown on the input's first `struct_size` bytes over the
/// defaults, writing the output's first `struct_size` bytes.
///
/// # Safety
/// As `gvf_dcf_step`, the pointers checked.
#[cold]
#[inline(never)]
unsafe fn step_other_sizes<C: StoredShape, const WIND: bool>(
    state: &State,
    pointers: (*const State, *const TickInput, *mut TickOutput),
    in_size: u32,
    out_size: u32,
) -> Result<gvf_dcf_status, Refused> {
    let served = accepts_size::<TickInput>(in_size) && accepts_size::<TickOutput>(out_size);
    if !served || state.flying_bits(C::TAG) != 0 {
        return Err(step_refusal(served, state).into());
    }
    let (state_ptr, input, output_out) = pointers;
    // SAFETY: the sizes were accepted; that many bytes are readable (and writable for the
    // output) per the contract.
    let input_value = unsafe { read_prefix(input, in_size) };
    let mut out = TickOutput::default();
    match fly::<C, WIND>(state, &input_value, &mut out)? {
        Some(degenerate) => {
            // SAFETY: as above.
            unsafe { write_prefix(output_out, out_size, out) };
            Ok(status_of_tracked(degenerate))
        }
        // SAFETY: the pointers were checked; gvf_dcf_step serves the sizes itself.
        None => Ok(unsafe { gvf_dcf_step(state_ptr, input, output_out) }),
    }
}

/// The wind-aware tick of a state flying circles: as `gvf_dcf_step`, but the circle of radius
/// `S = r + u` is flown with its centre moved by `(|w| / v) S` across the wind of
/// `gvf_dcf_set_wind` (`gvf_dcf_get_wind_center`), towards the side the aircraft flies downwind (its
/// fast side; the slow, upwind side comes nearer the input's centre), on which the phase (the polar
/// angle about the input's centre, as in calm air, sent in `DCF_THETA`) advances at nearly one rate
/// all the way round: a spread formation holds in wind. Neighbours are predicted at that rate's mean. Without a
/// wind (none set, a bound of 0, an airspeed below 1 m/s) it is `gvf_dcf_step` exactly. Every
/// aircraft of a formation must fly this tick, with (nearly) the same wind. The confinement disc is
/// `(r + pi k N)(1 + bound)`. Refusals as `gvf_dcf_step`.
///
/// # Safety
/// As `gvf_dcf_step`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gvf_dcf_step_wind(
    state: *const State,
    input: *const TickInput,
    output_out: *mut TickOutput,
) -> gvf_dcf_status {
    // SAFETY: forwarded.
    unsafe { step_with::<CircleFamily, true>(state, input, output_out) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::test_support::{flying_state, tick_input};

    /// Every tick entry, C and Rust, on `state`: the statuses, and whether each wrote its output.
    fn every_tick(state: &State) -> [(gvf_dcf_status, bool); 5] {
        let input = tick_input();
        let untouched = TickOutput {
            radius_command_m: -7.0,
            ..TickOutput::default()
        };
        let c = |entry: unsafe extern "C" fn(
            *const State,
            *const TickInput,
            *mut TickOutput,
        ) -> gvf_dcf_status| {
            let mut out = untouched;
            // SAFETY: valid pointers to values of their types.
            let status = unsafe { entry(state, &input, &mut out) };
            (status, out != untouched)
        };
        let rust = |result: Result<Option<DegenerateKind>, Error>, out: TickOutput| match result {
            Ok(_) => (GVF_DCF_STATUS_OK, out != untouched),
            Err(error) => (status_of(error), out != untouched),
        };
        let (mut plain, mut windy) = (untouched, untouched);
        [
            c(gvf_dcf_step),
            c(gvf_dcf_step_ellipse),
            c(gvf_dcf_step_wind),
            rust(state.step_into(&input, &mut plain), plain),
            rust(state.step_wind_into(&input, &mut windy), windy),
        ]
    }

    #[test]
    fn a_stored_tag_no_setter_writes_is_refused_by_every_tick_entry() {
        let mut state = flying_state();
        state.set_wind_bound(0.5).expect("in range");
        state
            .set_wind(&Wind {
                east_mps: 5.0,
                airspeed_mps: 13.0,
                ..Wind::default()
            })
            .expect("valid");
        let flying = every_tick(&state);
        assert_eq!(flying[0], (GVF_DCF_STATUS_OK, true));
        assert_eq!(flying[1], (GVF_DCF_STATUS_SHAPE_MISMATCH, false));
        assert_eq!(flying[2], (GVF_DCF_STATUS_OK, true));
        for bad in [2, 3, 0x8000_0000, u32::MAX] {
            for which in 0..2 {
                let mut poisoned = state;
                let (shape, wind) = poisoned.track_mut().tags_mut();
                *[shape, wind][which] = bad;
                let refused = every_tick(&poisoned);
                // An unknown shape: no entry flies it. An unknown wind: out of range for the
                // entries that read it (the wind ticks); the circle ticks read no wind.
                for (entry, got) in refused.iter().enumerate() {
                    let expected = match (which, entry) {
                        (0, _) => (GVF_DCF_STATUS_SHAPE_MISMATCH, false),
                        (_, 0 | 3) => (GVF_DCF_STATUS_OK, true),
                        (_, 1) => (GVF_DCF_STATUS_SHAPE_MISMATCH, false),
                        _ => (GVF_DCF_STATUS_OUT_OF_RANGE, false),
                    };
                    assert_eq!(*got, expected, "tag {which} = {bad:#x}, entry {entry}");
                }
            }
        }
    }

    #[test]
    fn a_state_overwritten_by_hand_gets_clear_statuses_from_the_c_tick() {
        let state = flying_state();
        let input = tick_input();
        type Overwrite = fn(&mut State);
        let cases: [(Overwrite, gvf_dcf_status); 5] = [
            (
                |s| s.config_mut().roll_max_rad = f32::NAN,
                GVF_DCF_STATUS_INVALID_CONFIG,
            ),
            (
                |s| s.config_mut().roll_max_rad = 3.0,
                GVF_DCF_STATUS_INVALID_CONFIG,
            ),
            (
                |s| s.config_mut().direction = 7,
                GVF_DCF_STATUS_INVALID_CONFIG,
            ),
            (
                |s| s.config_mut().gain_ke = f32::NAN,
                GVF_DCF_STATUS_OUT_OF_RANGE,
            ),
            (|s| *s.magic_mut() = 0, GVF_DCF_STATUS_NOT_INITIALIZED),
        ];
        for (i, (overwrite, expected)) in cases.iter().enumerate() {
            let mut bad = state;
            overwrite(&mut bad);
            let mut out = TickOutput::default();
            let before = out;
            // SAFETY: valid pointers to values of their types.
            let status = unsafe { gvf_dcf_step(&bad, &input, &mut out) };
            assert_eq!(status, *expected, "case {i}");
            assert_eq!(out, before, "case {i} wrote its output");
        }
        // The neighbour's phase (0.3 rad, received by flying_state) overwritten with infinity.
        let mut bad = state;
        let theta = bad
            .words_mut()
            .iter()
            .position(|w| *w == 0.3f32.to_bits())
            .expect("the phase is stored");
        bad.words_mut()[theta] = f32::INFINITY.to_bits();
        let mut out = TickOutput::default();
        // SAFETY: valid pointers to values of their types.
        let status = unsafe { gvf_dcf_step(&bad, &input, &mut out) };
        assert_eq!(status, GVF_DCF_STATUS_OUT_OF_RANGE);
    }
}
