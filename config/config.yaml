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

# A profile is a folder of scene files, one per run (<run>.json).
profiles:
  paper:
    scenes: config/scenes
    description: "Paper size: 4296 grains, 250 t* (run A: 5e7 collisions)."
  ci:
    scenes: config/scenes/ci
    description: "Reduced: 1074 grains, Lx = Ly = 0.5, 10 t* (run A: 2e6 collisions)."

# The runs of the paper and the measurements each one needs for the figures.
runs:
  A: [gr]
  B: [spectra]
  C: [gr, spectra]
  D: [spectra]
  E: [gr, order, spectra]
  F: [spectra]
  G: [spectra]

# Viewer sidecars built by default beside every run.h5 (XDMF for ParaView).
# GSD exports (OVITO) are built on request: results/<profile>/<run>/run.gsd
xdmf: true

# Threads a stage may use (the programs are single-threaded; this is what the
# scheduler reserves per job).
threads: 1
