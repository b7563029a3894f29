# flapsim: the two set-up commands of README.md.
#   make demo   install dependencies, build, run wing, sweep, optimisation, vehicle, overset, flow, coupled and calibration cases, write plots
#   make test   install dependencies, build, run the whole test suite
BUILD     ?= build
BUILD_TYPE ?= Release
CMAKE_FLAGS ?=
JOBS      ?= $(shell nproc)
FLAPSIM    = $(BUILD)/bin/flapsim
DEMO_DIR  ?= runs/demo
CTEST_ARGS ?=

.PHONY: all deps configure build test demo bench paraview-check clean

all: build

deps:
	scripts/install-deps

configure: deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS) $(CTEST_ARGS)

demo: build
	$(FLAPSIM) wing cases/wing/mav1_passive_p4.yaml --out $(DEMO_DIR)/mav1-passive-p4
	$(FLAPSIM) plot $(DEMO_DIR)/mav1-passive-p4
	$(FLAPSIM) calibrate cases/calibrate/mav1_p4_from_qs.yaml $(DEMO_DIR)/mav1-passive-p4 \
	  --out $(DEMO_DIR)/calibrate-p4-from-qs
	$(FLAPSIM) plot $(DEMO_DIR)/calibrate-p4-from-qs
	$(FLAPSIM) sweep cases/wing/hinge_stiffness_study.yaml \
	  --vary 'hinge.stiffness=1 uN*m/rad,2 uN*m/rad,3 uN*m/rad,4 uN*m/rad' \
	  --vary 'kinematics.flap.frequency=100 Hz,120 Hz' --out $(DEMO_DIR)/hinge-stiffness-sweep
	$(FLAPSIM) plot $(DEMO_DIR)/hinge-stiffness-sweep
	$(FLAPSIM) optimize cases/optimize/mav1_wing_lift_per_power.yaml --out $(DEMO_DIR)/optimize-lift-per-power
	$(FLAPSIM) plot $(DEMO_DIR)/optimize-lift-per-power
	$(FLAPSIM) mav cases/mav/mav1_clamped_mixed_frequency.yaml --out $(DEMO_DIR)/mav1-clamped
	$(FLAPSIM) plot $(DEMO_DIR)/mav1-clamped
	$(FLAPSIM) mav cases/mav/mav2_underwater_test1.yaml --out $(DEMO_DIR)/mav2-underwater
	$(FLAPSIM) plot $(DEMO_DIR)/mav2-underwater
	$(FLAPSIM) mesh assemble cases/cfd/overset_moving_cylinder.yaml --out $(DEMO_DIR)/overset-cylinder
	$(FLAPSIM) plot $(DEMO_DIR)/overset-cylinder
	$(FLAPSIM) cfd cases/cfd/cavity_re100.yaml --out $(DEMO_DIR)/cavity-re100
	$(FLAPSIM) plot $(DEMO_DIR)/cavity-re100
	$(FLAPSIM) cfd cases/cfd/moving_cylinder.yaml --set time.end=30 --out $(DEMO_DIR)/moving-cylinder-flow
	$(FLAPSIM) plot $(DEMO_DIR)/moving-cylinder-flow
	$(FLAPSIM) cfd cases/cfd/cavity_immersed_cylinder.yaml --set 'blocks.background.generate.cells=[60, 60]' \
	  --out $(DEMO_DIR)/cavity-immersed-cylinder
	$(FLAPSIM) plot $(DEMO_DIR)/cavity-immersed-cylinder
	$(FLAPSIM) cfd cases/cfd/mav1_wing_steady_3d.yaml --out $(DEMO_DIR)/mav1-wing-steady-3d
	$(FLAPSIM) plot $(DEMO_DIR)/mav1-wing-steady-3d
	$(FLAPSIM) fsi cases/fsi/passive_section_air.yaml --out $(DEMO_DIR)/passive-section-air
	$(FLAPSIM) plot $(DEMO_DIR)/passive-section-air
	$(FLAPSIM) calibrate cases/calibrate/section_air_from_cfd.yaml $(DEMO_DIR)/passive-section-air \
	  --out $(DEMO_DIR)/calibrate-section-air
	$(FLAPSIM) plot $(DEMO_DIR)/calibrate-section-air
	$(FLAPSIM) fsi cases/fsi/ellipse_free_decay.yaml --out $(DEMO_DIR)/ellipse-free-decay
	$(FLAPSIM) plot $(DEMO_DIR)/ellipse-free-decay
	@echo "demo results and plots in $(DEMO_DIR)/ (see sweep.md for the Table 2.2-style table)"

bench: build
	$(BUILD)/bench/flapsim_bench_wing
	$(BUILD)/bench/flapsim_bench_mav
	$(BUILD)/bench/flapsim_bench_overset
	$(BUILD)/bench/flapsim_bench_linear
	$(BUILD)/bench/flapsim_bench_cfd
	$(BUILD)/bench/flapsim_bench_fsi

# Opens the demo's mesh and flow runs in ParaView (its own readers): installs Debian's
# python3-paraview (about 300 MB, so not part of deps), then scripts/paraview_check.py.
paraview-check: demo
	command -v pvpython >/dev/null || { SUDO=; [ "$$(id -u)" -eq 0 ] || SUDO=sudo; \
	  $$SUDO apt-get update -qq && $$SUDO apt-get install -y -qq --no-install-recommends python3-paraview; }
	pvpython scripts/paraview_check.py $(DEMO_DIR)/overset-cylinder $(DEMO_DIR)/cavity-re100 \
	  $(DEMO_DIR)/moving-cylinder-flow $(DEMO_DIR)/cavity-immersed-cylinder

clean:
	rm -rf $(BUILD)
