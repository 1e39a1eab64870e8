<!--
  gvf_dcf: drop-in replacement for the upstream distributed_circular_formation module, with the
  mathematics in the gvf_dcf Rust library (libgvf_dcf.a). SPDX-License-Identifier: MIT OR Apache-2.0

  No DOCTYPE line on purpose: Paparazzi proves a module file against the DTD its DOCTYPE names, which
  would have to sit beside this file out of tree (PAPARAZZI_MODULES_PATH). scripts/validate-xml and
  scripts/paparazzi-check validate it against the tree's conf/modules/module.dtd.
-->
<module name="gvf_dcf" dir="gvf_dcf">
  <doc>
    <description>
Distributed circular formation (DCF) on a guidance-vector-field (GVF) circle, for fixed-wing aircraft.

Garcia de Marina, Sun, Bronz, Hattenberger, "Circular formation control of fixed-wing UAVs with
constant speeds". Every navigation tick the flight-plan function distributed_circular(WP) reads the state
estimate, hands it to the Rust library (gvf_dcf_step) and, in AUTO2 only, flies the roll set point it
returns (bounded by h_ctl_roll_max_setpoint, lateral_mode = LATERAL_MODE_ROLL). Each aircraft tracks the
circle of radius r + u around WP, with u = -s k sum(e_ij) over the neighbours whose DCF_THETA is at most
timeout ms old; in AUTO2 it sends its own phase (DCF_THETA, receiver = neighbour) every broadtime ms.
Neighbours and desired angles arrive from the ground with DCF_REG_TABLE (desired_sigma in tenths of a
degree; nei_id 0 clears the table), as sent by the upstream dcfInitTables.py script.

Same flight-plan function, messages, airframe defines and GCS settings (dcf_control.k, .radius,
.timeout, .broadtime) as the upstream module. With gvf_module loaded, the direction and the gains are
the GVF module's (gvf_control.s, gvf_ellipse_par.ke, .kn), as upstream; without it, DCF_S, DCF_KE and
DCF_KN. Differences: errors are wrapped into (-pi, pi] after subtracting the desired angle (the paper's
confinement holds); registrations and settings the library refuses are reported with an INFO_MSG and
the previous value is kept; neighbour phases are predicted forward by their age (DCF_PREDICT_PHASE).

The formation also flies ellipses: distributed_elliptical(WP, a, b, alpha), semi-axes a (along east before
the rotation) and b in m, alpha in rad clockwise (the GVF module's gvf_ellipse_wp convention); the phase
is the share of the perimeter, so the paper's analysis carries over. Also offers plain GVF orbits for
standby: gvf_dcf_circle_wp(WP, radius) and gvf_dcf_ellipse_wp(WP, a, b, alpha) (alpha in rad).

The library is built by Paparazzi's own cargo step (Makefile.ac, RUST_MODULES) from the crate's
staticlib/ folder, for the RUST_ARCH this module chooses from the board's float ABI.
    </description>
    <section name="DCF" prefix="DCF_">
      <define name="MAX_NEIGHBORS" value="4" description="largest number of neighbours (at most GVF_DCF_MAX_NEIGHBORS = 8); also the number of slots in the DCF telemetry"/>
      <define name="GAIN_K" value="10" unit="m/rad" description="formation gain k; must satisfy RADIUS - pi GAIN_K N &gt;= 1 m for N registered neighbours"/>
      <define name="RADIUS" value="80" unit="m" description="nominal radius r of the formation circle (distributed_elliptical takes its ellipse from the flight plan)"/>
      <define name="TIMEOUT" value="1500" unit="ms" description="a neighbour's phase older than this is left out of the formation law"/>
      <define name="BROADTIME" value="200" unit="ms" description="period of the DCF_THETA broadcast in AUTO2 (upstream's documented name DCF_BROAD_TIME is accepted too)"/>
      <define name="KE" value="1" description="GVF gain ke (convergence to the circle; the level-set error is normalised); the GVF module's ellipse ke when it is loaded"/>
      <define name="KN" value="1" unit="1/s" description="GVF gain kn (alignment with the field); the GVF module's ellipse kn when it is loaded"/>
      <define name="S" value="1" description="direction: 1 clockwise, -1 counter-clockwise (seen from above, north up); the GVF module's direction when it is loaded"/>
      <define name="ROLL_MAX" value="GVF_DCF_MAX_ROLL_RAD" unit="rad" description="roll limit inside the library; the glue also bounds with h_ctl_roll_max_setpoint"/>
      <define name="PREDICT_PHASE" value="1" description="1: predict each neighbour's phase forward by its age at the nominal rate -s v / r; 0: use it as received (upstream)"/>
      <define name="SEND_GVF_TELEMETRY" value="TRUE" description="send the GVF telemetry message while a flight-plan function of this module flies"/>
      <define name="WIND_SOURCE" value="0" description="what the circle formation knows of the wind (gvf_dcf_step_wind: each circle moves across the wind, so a spread formation holds its angles in wind): 0 none (upstream's law), 1 Paparazzi's state (stateGetHorizontalWindspeed_f, stateGetAirspeed_f: a wind estimator or air-data module must fill them), 2 the library's on-board estimate from the ground velocity (ready after about 230 degrees of a lap). Every aircraft of a formation must use the same source"/>
      <define name="WIND_RATIO_MAX" value="0.5" description="strongest wind accounted for, as a share of the airspeed, at most GVF_DCF_MAX_WIND_RATIO = 0.8 (a stronger one is scaled down to it); the confinement disc grows to (RADIUS + pi GAIN_K N)(1 + WIND_RATIO_MAX)"/>
      <define name="WIND_TAU" value="60" unit="s" description="time constant of the on-board wind estimate (DCF_WIND_SOURCE 2)"/>
      <define name="LINK_LATENCY" value="0" unit="ms" description="the link's latency: a DCF_THETA is aged as measured this long before it arrived (at most TIMEOUT)"/>
      <define name="PHASE_GATE" value="0.35" unit="rad" description="a DCF_THETA further than this from the prediction of the neighbour's fresh record (a late or reordered message) is kept out, at most twice in a row; 0 turns the gate off"/>
    </section>
    <configure name="GVF_DCF_CRATE_DIR" value="$(PAPARAZZI_HOME)/sw/ext/gvf_dcf" description="folder of the gvf_dcf crate (this repository): include/gvf_dcf.h, staticlib/ (built by Paparazzi's cargo step) and target/$(RUST_ARCH)/release/libgvf_dcf.a"/>
    <configure name="GVF_DCF_RUST_ARCH" value="" description="Rust target of the library on ap; default from the board: thumbv7em-none-eabihf for USE_FPU=hard, thumbv7em-none-eabi (FPU on, floats passed in core registers) for USE_FPU=softfp, thumbv7m-none-eabi for a Cortex-M3"/>
  </doc>
  <settings>
    <dl_settings>
      <dl_settings name="DCF">
        <dl_settings name="Control">
          <dl_setting var="dcf_control.k" min="0" max="20" step="0.2" shortname="Gain" unit="m/rad" header="gvf_dcf/gvf_dcf_pprz" handler="SetK" param="DCF_GAIN_K"/>
          <dl_setting var="dcf_control.radius" min="0" max="200" step="1" shortname="Radius" unit="m" header="gvf_dcf/gvf_dcf_pprz" handler="SetRadius" param="DCF_RADIUS"/>
          <dl_setting var="dcf_control.timeout" min="0" max="5000" step="1" shortname="Timeout" unit="ms" type="uint16" header="gvf_dcf/gvf_dcf_pprz" handler="SetTimeout" param="DCF_TIMEOUT"/>
          <dl_setting var="dcf_control.broadtime" min="0" max="1000" step="1" shortname="Broadcasting" unit="ms" type="uint16" header="gvf_dcf/gvf_dcf_pprz" handler="SetBroadtime" param="DCF_BROADTIME"/>
          <dl_setting var="dcf_control.ke" min="0" max="10" step="0.1" shortname="ke" header="gvf_dcf/gvf_dcf_pprz" handler="SetKe" param="DCF_KE"/>
          <dl_setting var="dcf_control.kn" min="0" max="10" step="0.1" shortname="kn" unit="1/s" header="gvf_dcf/gvf_dcf_pprz" handler="SetKn" param="DCF_KN"/>
          <dl_setting var="dcf_control.s" min="-1" max="1" step="2" shortname="direction" type="int8" values="CCW|_|CW" header="gvf_dcf/gvf_dcf_pprz" handler="SetS" param="DCF_S"/>
          <dl_setting var="dcf_control.wind_source" min="0" max="2" step="1" shortname="wind" type="uint8" values="none|state|estimate" header="gvf_dcf/gvf_dcf_pprz" handler="SetWindSource" param="DCF_WIND_SOURCE"/>
          <dl_setting var="dcf_control.latency" min="0" max="1500" step="10" shortname="Latency" unit="ms" type="uint16" header="gvf_dcf/gvf_dcf_pprz" handler="SetLatency" param="DCF_LINK_LATENCY"/>
          <dl_setting var="dcf_control.gate" min="0" max="3.14" step="0.01" shortname="Gate" unit="rad" alt_unit="deg" alt_unit_coef="57.29578" header="gvf_dcf/gvf_dcf_pprz" handler="SetGate" param="DCF_PHASE_GATE"/>
        </dl_settings>
        <dl_settings name="Link">
          <dl_setting var="gvf_dcf_pprz.gated_thetas" min="0" max="65535" step="1" shortname="gated" type="uint16"/>
          <dl_setting var="gvf_dcf_pprz.wind_east" min="-30" max="30" step="0.1" shortname="wind east" unit="m/s"/>
          <dl_setting var="gvf_dcf_pprz.wind_north" min="-30" max="30" step="0.1" shortname="wind north" unit="m/s"/>
        </dl_settings>
      </dl_settings>
    </dl_settings>
  </settings>
  <dep>
    <!-- gvf_common is not required: a fixed-wing aircraft flies without it (then the glue flies the
         library's roll set point); when it is loaded (by gvf_classic or gvf_module, or by the airframe,
         as a rover must: its steering reads the turn rate there) it is initialised first -->
    <conflicts>distributed_circular_formation</conflicts>
    <recommends>gvf_common</recommends>
  </dep>
  <header>
    <!-- includes gvf_dcf_nav.h, gvf_dcf_datalink.h and gvf_dcf_settings.h: the settings' header
         "gvf_dcf/gvf_dcf_pprz" declares every handler -->
    <file name="gvf_dcf_pprz.h"/>
  </header>
  <init fun="gvf_dcf_pprz_init()"/>
  <datalink message="DCF_REG_TABLE" fun="gvf_dcf_pprz_parse_reg_table(buf)"/>
  <datalink message="DCF_THETA" fun="gvf_dcf_pprz_parse_theta(buf)" class="telemetry"/>
  <makefile target="ap|nps">
    <configure name="GVF_DCF_CRATE_DIR" default="$(PAPARAZZI_HOME)/sw/ext/gvf_dcf"/>
    <include name="$(GVF_DCF_CRATE_DIR)/include"/>
    <!-- the module's file (state, airframe defines, init) and one file per job, as Paparazzi splits a
         module: flight-plan functions, the aircraft side of a tick, datalink, settings, wind source,
         telemetry -->
    <file name="gvf_dcf_pprz.c"/>
    <file name="gvf_dcf_nav.c"/>
    <file name="gvf_dcf_control.c"/>
    <file name="gvf_dcf_datalink.c"/>
    <file name="gvf_dcf_settings.c"/>
    <file name="gvf_dcf_wind.c"/>
    <file name="gvf_dcf_telemetry.c"/>
    <raw>
# Paparazzi's cargo step (Makefile.ac, build_rust_modules) runs
#   cargo build --target $(RUST_ARCH) --release --features use_std|not_std
# in every folder of RUST_MODULES; Makefile.chibios and Makefile.nps link $(RUST_LIBS) from $(RUST_DIRS).
# The staticlib crate shares the workspace's target folder.
RUST_MODULES += $(GVF_DCF_CRATE_DIR)/staticlib
RUST_DIRS += $(GVF_DCF_CRATE_DIR)/target/$(RUST_ARCH)/release
    </raw>
  </makefile>
  <makefile target="nps">
    <raw>
# NPS links with g++, whose driver takes every -lm out of its place and puts libm after -lstdc++,
# behind this library: the C code's fmodf, sqrtf... then come from the archive's compiler_builtins
# copies (fmodf's member also needs a rust_eh_personality that nothing defines). -Wl,-lm reaches the
# linker where it stands, ahead of the library; -lm after it: it calls sqrtf.
RUST_LIBS += -Wl,-lm -lgvf_dcf -lm
    </raw>
  </makefile>
  <makefile target="ap" cond="ifeq ($(ARCH), chibios)">
    <raw>
# The library's float ABI must be the board's: a hard-float archive in a softfp image would pass
# floats in the wrong registers, and ChibiOS links with --no-warn-mismatch, which hides it.
ifeq ($(GVF_DCF_RUST_ARCH),)
  ifeq ($(MCU),cortex-m3)
    GVF_DCF_RUST_ARCH = thumbv7m-none-eabi
  else ifeq ($(USE_FPU),softfp)
    GVF_DCF_RUST_ARCH = thumbv7em-none-eabi
  else ifeq ($(USE_FPU),no)
    $(error gvf_dcf: USE_FPU=no on a $(MCU): set GVF_DCF_RUST_ARCH to a Rust target without an FPU)
  else
    # USE_FPU=hard, or unset (Makefile.chibios defaults to hard)
    GVF_DCF_RUST_ARCH = thumbv7em-none-eabihf
  endif
endif
RUST_ARCH := $(GVF_DCF_RUST_ARCH)
# A Rust staticlib for a bare-metal target carries weak copies of memcpy, memset, the C math API
# (atan2f, sinf, sqrtf...) and the __aeabi_* helpers; the first archive that defines a symbol wins,
# and the g++ driver that links ChibiOS firmware moves the -lm of ULIBS behind RUST_LIBS. Without
# newlib and libgcc ahead of the library, the whole autopilot would call Rust's copies (the libm
# crate's sinf computes in f64: soft-float on this FPU). -l:libm.a is a plain archive name, which
# the driver leaves where it is; -lm after the library: it calls sqrtf.
RUST_LIBS += -l:libm.a -l:libc.a -lgcc -lgvf_dcf -lm
    </raw>
  </makefile>
  <makefile target="ap" cond="ifneq ($(ARCH), chibios)">
    <raw>
$(error gvf_dcf: the Rust library is linked on ChibiOS boards only (Paparazzi links RUST_LIBS in Makefile.chibios and Makefile.nps), not on ARCH=$(ARCH))
    </raw>
  </makefile>
</module>
