<!DOCTYPE module SYSTEM "module.dtd">
<!--
  gvf_dcf: drop-in replacement for the upstream distributed_circular_formation module, with the
  mathematics in the gvf_dcf Rust library (libgvf_dcf.a). SPDX-License-Identifier: MIT OR Apache-2.0
-->
<module name="gvf_dcf" dir="multi/gvf_dcf">
  <doc>
    <description>
Distributed circular formation (DCF) on a guidance-vector-field (GVF) circle, for fixed-wing aircraft.

Garcia de Marina, Sun, Bronz, Hattenberger, "Circular formation control of fixed-wing UAVs with
constant speeds". Every navigation tick the flight-plan function distributed_circular(WP) reads the state
estimate, hands it to the Rust library (gvf_dcf_step) and, in AUTO2 only, flies the roll set point it
returns (bounded by h_ctl_roll_max_setpoint, lateral_mode = LATERAL_MODE_ROLL). Each aircraft tracks the
circle of radius r + u around WP, with u = -s k sum(e_ij) over the neighbours whose DCF_THETA is at most
timeout ms old; in AUTO2 it sends its own phase (DCF_THETA, pprzlink v2, receiver = neighbour) every
broadtime ms. Neighbours and desired angles arrive from the ground with DCF_REG_TABLE (desired_sigma in
tenths of a degree; nei_id 0 clears the table), as sent by the upstream dcfInitTables.py script.

Same flight-plan function, messages, airframe defines and GCS settings as the upstream module. Differences:
errors are wrapped into (-pi, pi] after subtracting the desired angle (the paper's confinement holds);
registrations and settings the library refuses (full table, r - pi k N below 1 m, values out of range)
are reported with an INFO_MSG and counted, and the previous value is kept; phases are kept at full float
precision (not deci-degrees); neighbour phases are predicted forward by their age (DCF_PREDICT_PHASE);
the DCF telemetry sends negative values as negative int16 (no unsigned cast), saturating at int16.

Also offers plain GVF orbits for standby: gvf_dcf_circle_wp(WP, radius) and
gvf_dcf_ellipse_wp(WP, a, b, alpha_deg).

Build the library first (see paparazzi_module/README.md): for ChibiOS boards
scripts/build-thumbv7em (target thumbv7em-none-eabihf), for NPS
cargo rustc --release --lib --crate-type staticlib --target x86_64-unknown-linux-gnu.
    </description>
    <section name="DCF" prefix="DCF_">
      <define name="MAX_NEIGHBORS" value="4" description="largest number of neighbours (at most GVF_DCF_MAX_NEIGHBORS = 8); also the number of slots in the DCF telemetry"/>
      <define name="GAIN_K" value="10" unit="m/rad" description="formation gain k; must satisfy RADIUS - pi GAIN_K N &gt;= 1 m for N registered neighbours"/>
      <define name="RADIUS" value="80" unit="m" description="nominal radius r of the formation circle"/>
      <define name="TIMEOUT" value="1500" unit="ms" description="a neighbour's phase older than this is left out of the formation law"/>
      <define name="BROADTIME" value="200" unit="ms" description="period of the DCF_THETA broadcast in AUTO2 (upstream's documented name DCF_BROAD_TIME is accepted too)"/>
      <define name="KE" value="1" description="GVF gain ke (convergence to the circle; the level-set error is normalised)"/>
      <define name="KN" value="1" unit="1/s" description="GVF gain kn (alignment with the field)"/>
      <define name="S" value="1" description="direction: 1 clockwise, -1 counter-clockwise (seen from above, north up)"/>
      <define name="ROLL_MAX" value="GVF_DCF_MAX_ROLL_RAD" unit="rad" description="roll limit inside the library; the glue also bounds with h_ctl_roll_max_setpoint"/>
      <define name="PREDICT_PHASE" value="1" description="1: predict each neighbour's phase forward by its age at the nominal rate -s v / r; 0: use it as received (upstream)"/>
      <define name="SEND_GVF_TELEMETRY" value="TRUE" description="register the GVF telemetry message; set FALSE when gvf_classic is loaded too"/>
    </section>
    <configure name="GVF_DCF_CRATE_DIR" value="$(PAPARAZZI_HOME)/sw/ext/gvf_dcf" description="folder of the gvf_dcf Rust crate (include/gvf_dcf.h and target/$(RUST_ARCH)/release/libgvf_dcf.a)"/>
  </doc>
  <settings>
    <dl_settings>
      <dl_settings name="DCF">
        <dl_setting var="gvf_dcf_pprz.k" min="0" max="20" step="0.1" shortname="k" unit="m/rad" module="multi/gvf_dcf/gvf_dcf_pprz" handler="SetK" param="DCF_GAIN_K"/>
        <dl_setting var="gvf_dcf_pprz.radius" min="0" max="200" step="1" shortname="radius" unit="m" module="multi/gvf_dcf/gvf_dcf_pprz" handler="SetRadius" param="DCF_RADIUS"/>
        <dl_setting var="gvf_dcf_pprz.timeout" min="0" max="5000" step="10" shortname="timeout" unit="ms" type="uint32" module="multi/gvf_dcf/gvf_dcf_pprz" handler="SetTimeout" param="DCF_TIMEOUT"/>
        <dl_setting var="gvf_dcf_pprz.broadtime" min="0" max="1000" step="10" shortname="broadtime" unit="ms" type="uint32" module="multi/gvf_dcf/gvf_dcf_pprz" handler="SetBroadtime" param="DCF_BROADTIME"/>
        <dl_setting var="gvf_dcf_pprz.ke" min="0" max="10" step="0.1" shortname="ke" module="multi/gvf_dcf/gvf_dcf_pprz" handler="SetKe" param="DCF_KE"/>
        <dl_setting var="gvf_dcf_pprz.kn" min="0" max="10" step="0.1" shortname="kn" unit="1/s" module="multi/gvf_dcf/gvf_dcf_pprz" handler="SetKn" param="DCF_KN"/>
        <dl_setting var="gvf_dcf_pprz.s" min="-1" max="1" step="2" shortname="s" type="int8" values="CCW|_|CW" module="multi/gvf_dcf/gvf_dcf_pprz" handler="SetS" param="DCF_S"/>
        <dl_setting var="gvf_dcf_pprz.refused_settings" min="0" max="65535" step="1" shortname="refused_settings" type="uint16"/>
        <dl_setting var="gvf_dcf_pprz.refused_registrations" min="0" max="65535" step="1" shortname="refused_regs" type="uint16"/>
      </dl_settings>
    </dl_settings>
  </settings>
  <dep>
    <conflicts>distributed_circular_formation</conflicts>
  </dep>
  <header>
    <file name="gvf_dcf_pprz.h"/>
  </header>
  <init fun="gvf_dcf_pprz_init()"/>
  <datalink message="DCF_REG_TABLE" fun="gvf_dcf_pprz_parse_reg_table(buf)"/>
  <datalink message="DCF_THETA" fun="gvf_dcf_pprz_parse_theta(buf)" class="telemetry"/>
  <makefile target="ap|nps" firmware="fixedwing">
    <configure name="GVF_DCF_CRATE_DIR" default="$(PAPARAZZI_HOME)/sw/ext/gvf_dcf"/>
    <include name="$(GVF_DCF_CRATE_DIR)/include"/>
    <file name="gvf_dcf_pprz.c"/>
  </makefile>
  <makefile target="ap" firmware="fixedwing" cond="ifeq ($(ARCH), chibios)">
    <raw>
# Paparazzi's Rust staticlib support: Makefile.chibios links $(RUST_LIBS) from $(RUST_DIRS);
# ChibiOS boards set RUST_ARCH = thumbv7em-none-eabihf. -lm after the library: it calls sqrtf.
RUST_MODULES += $(GVF_DCF_CRATE_DIR)
RUST_DIRS += $(GVF_DCF_CRATE_DIR)/target/$(RUST_ARCH)/release
RUST_LIBS += -lgvf_dcf -lm
    </raw>
  </makefile>
  <makefile target="ap" firmware="fixedwing" cond="ifneq ($(ARCH), chibios)">
    <raw>
$(error gvf_dcf: the Rust library is only linked on ChibiOS boards (RUST_ARCH), not on ARCH=$(ARCH))
    </raw>
  </makefile>
  <makefile target="nps" firmware="fixedwing">
    <raw>
# Makefile.nps links $(RUST_LIBS) from $(RUST_DIRS); the host triple unless the build sets RUST_ARCH.
RUST_ARCH ?= x86_64-unknown-linux-gnu
RUST_MODULES += $(GVF_DCF_CRATE_DIR)
RUST_DIRS += $(GVF_DCF_CRATE_DIR)/target/$(RUST_ARCH)/release
RUST_LIBS += -lgvf_dcf -lm
    </raw>
  </makefile>
</module>
