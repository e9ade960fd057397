# granular-shear workflow configuration (validated against config.schema.json).
#
# Which profile `snakemake` builds when no target is named. Every output path
# carries its profile (results/<profile>/...), so a named target such as
# results/paper/E/spectra.h5 builds in that profile whatever this says.
# Override on the command line: snakemake --cores 2 --config profile=paper
profile: ci

# Where the stage programs live (initialise, shear, measure-gr, measure-order,
# spectra); relative to the repository root.
bin: build/bin

# Root of every generated file: <results>/<profile>/<run>/*.h5, figures/, report.html
results: results

# A profile is a folder of scene files, one per run (<run>.json), and a
# description the report prints under its title.
profiles:
  paper:
    scenes: config/scenes
    description: "Paper size: 4296 grains, 250 t* (run A: 5e7 collisions)."
  ci:
    scenes: config/scenes/ci
    description: >-
      Reduced: 1074 grains, Lx = Ly = 0.5, 10 t* (run A: 2e6 collisions); the paper windows
      are clipped or mapped onto these short runs, so the comparison with the paper is a
      smoke test, not a result.

# The runs of the paper and the measurements each one needs for the figures.
runs:
  A: [gr]
  B: [spectra]
  C: [gr, spectra]
  D: [spectra]
  E: [gr, order, spectra]
  F: [spectra]
  G: [spectra]

# Extra seeds of the runs, per profile (a list for every run, or per run),
# for verdicts that survive a change of seed: the report gives a verdict only
# where every seed agrees, and shows their spread. A run that costs more than
# about 5 CPU minutes keeps one seed (the paper profile's runs but A). The ci
# profiles judge each claim over two seeds, the fewest that show a spread: a
# third cost make test 70 CPU-s (ci run B alone 20).
seeds:
  ci: [2]
  paper: {A: [2, 3]}
  ci-calibrated: [2]
  paper-calibrated: [2, 3]  # every calibrated run has three seeds (the states are looser, the runs cheaper)

# Viewer sidecars built by default beside every run.h5 (XDMF for ParaView).
# GSD exports (OVITO) are built on request: results/<profile>/<run>/run.gsd
xdmf: true

# Threads a stage may use (the programs are single-threaded; this is what the
# scheduler reserves per job).
threads: 1

# The paper where its numbers hold (docs/FIDELITY.md, workflow/rules/calibration.smk):
# each run under `fit`, between its walls at the profile's size, over its scan of
# solid fractions with every seed, for `t_star` with the first `transient` left
# out (a steady mean: the ci runs themselves are far too short); the claim of
# claims.yaml it is fitted to gives the number and the tolerance. Runs under
# `follow` take the phi of the run named (the same stated solid fraction, the
# nearest grains). Each profile here gets a calibrated twin,
# <profile>-calibrated: its scenes, generated under results/, are the base's
# with the calibrated phi; the base profile's report judges both.
calibration:
  ci:
    t_star: 20
    transient: 8
    seeds: [1, 2]  # two seeds at ci size keep make test short; the paper's has three
    fit:
      # Run A's number belongs to its first collisions (5e7 in the paper): it keeps its
      # own length; random close packing (0.645 of the free volume) ends its scan at 0.605.
      A: {claim: mft_A, solid_fraction: [0.6, 0.605], length: own, nearest: true}
      B: {claim: meanP_B, solid_fraction: [0.37, 0.38, 0.39], check: [mean_free_time]}
      E:
        claim: meanP_E
        solid_fraction: [0.46, 0.47, 0.48]
        order: true
        check: [crystalline_fraction, crystal_z_min, crystal_z_max]
      F: {claim: meanP_F, solid_fraction: [0.56, 0.565, 0.57]}
    follow: {C: B, D: B, G: E}
  paper:
    t_star: 20
    transient: 8
    seeds: [1, 2, 3]
    fit:
      A: {claim: mft_A, solid_fraction: [0.59, 0.6, 0.605], length: own, nearest: true}
      B: {claim: meanP_B, solid_fraction: [0.35, 0.36, 0.37, 0.38, 0.39, 0.4], check: [mean_free_time]}
      E:
        claim: meanP_E
        solid_fraction: [0.44, 0.45, 0.46, 0.47, 0.48, 0.49, 0.5, 0.51]
        order: true
        check: [crystalline_fraction, crystal_z_min, crystal_z_max]
      F: {claim: meanP_F, solid_fraction: [0.55, 0.56, 0.565, 0.57, 0.575]}
    follow: {C: B, D: B, G: E}

# Why our stresses differ from the paper's (docs/FIDELITY.md): `snakemake
# --cores 2 fidelity --config profile=paper`. theory: smooth spheres in
# Lees-Edwards shear (a cube of `grains`) over restitution x solid_fraction,
# against kinetic theory; le: the collision laws of `runs` in Lees-Edwards
# shear, grains as large as in their cell; couette: `runs` between their
# walls over solid_fraction; reading: `runs` under each reading of what the
# paper left open (granular_workflow/fidelity.py). t_star the run length, transient the
# start left out of every average (t*).
fidelity:
  ci:
    theory: {grains: 500, t_star: 16, transient: 6, restitution: [0.84], solid_fraction: [0.1, 0.3]}
    le: {runs: [C], grains: 500, t_star: 8, transient: 3, solid_fraction: [0.565]}
    couette: {runs: [C], solid_fraction: [0.5, 0.565], t_star: 3, transient: 1}
  paper:
    theory:
      grains: 1372
      t_star: 60
      transient: 20
      restitution: [0.93, 0.84]
      solid_fraction: [0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.565, 0.6]
    le:
      runs: [B, E]  # C's grains are E's (smooth, e 0.93)
      grains: 1372
      t_star: 40
      transient: 15
      collisions: 3.0e+8  # B's grains at 0.6 (run A's) near collapse: 4e7 collisions per t*
      solid_fraction: [0.4, 0.45, 0.5, 0.53, 0.565, 0.6]
    couette:
      runs: [B, C, E]
      solid_fraction: [0.4, 0.45, 0.5, 0.53, 0.565, 0.6]
      t_star: 40
      transient: 20
      collisions: 6.0e+8  # B at 0.6 (run A's grains) is barely shearable
    reading: {runs: [B, E], t_star: 40, transient: 20, collisions: 6.0e+8}

# Speed against accuracy (issue 6): `snakemake --cores 2 tradeoff`. Per
# profile and run (B, E), derived scenes of the profile's scene turn one knob
# at a time from `base`, with `size` x `t_star` a grid; each point runs with
# every seed of `seeds` and is compared with `reference`, the largest and
# longest run (its own seeds). size is Lx = Ly (grains round(4296 Lx Ly), 20 Lx
# hemispheres per side, phi and Lz kept); t_star the run length, transient the
# discarded start, sample the stress interval (all t*); tc the TC time (s).
# report: the profile's report.html carries the tradeoff section (and so
# the default target builds the sweep). See docs/WORKFLOW.md.
tradeoff:
  ci:
    report: true
    runs:
      B:
        seeds: [1, 2]
        size: [0.25, 0.3]
        t_star: [1, 2]
        base: {size: 0.25, t_star: 2, transient: 0.5}
        transient: [0.25, 1]
        sample: [0.02]
        tc: [1.0e-5]
        reference: {size: 0.35, t_star: 2, seeds: [1]}
      E:
        seeds: [1, 2]
        size: [0.25]
        t_star: [0.03, 0.06]
        base: {size: 0.25, t_star: 0.06, transient: 0.015, sample: 0.0005}
        transient: [0.03]
        sample: [0.001]
        reference: {size: 0.3, t_star: 0.06, seeds: [1]}
  paper:
    # Not in the paper report by default (make paper stays about an hour):
    # run it with `snakemake --cores 2 tradeoff --config profile=paper`, or
    # set report: true to make the report wait for it.
    # 1.4 CPU-hours in all: run E's half 0.65, run B's
    # 0.75. Run B's first t* is most of each of its runs' cost (the packing
    # relaxes under shear: 7e8 of the reference's 1e9 collisions, 12 CPU
    # minutes at 17184 grains).
    report: false
    runs:
      B:
        seeds: [1, 2]
        size: [0.25, 0.5, 1.0]
        t_star: [10, 25]
        base: {size: 1.0, t_star: 25, transient: 5}
        transient: [2, 10]
        sample: [0.02]
        tc: [1.0e-5]
        reference: {size: 2.0, t_star: 25, seeds: [1]}
      E:
        # Run E's own window starts at t* 20 (its PDF after the crystal
        # formed): the sweep runs 25 and 50 t*, transient 10 to 30.
        seeds: [1, 2]
        size: [0.5, 1.0]
        t_star: [25, 50]
        base: {size: 1.0, t_star: 50, transient: 20, sample: 0.005}
        transient: [10, 30]
        sample: [0.02]
        reference: {size: 2.0, t_star: 50, seeds: [1]}
