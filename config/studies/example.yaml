# A study in one file (docs/WORKFLOW.md, "A study in one file"):
#   snakemake --cores 2 study --config study=example
# At ci size (run E's 1074 grains, 20 t*), so make test runs it; copy it and
# give it profile: paper and 50 t* for the question at the paper's size.
question: "Run E's grains at phi 0.48 with Walton friction mu 0, 0.1, 0.2, 0.4: how do the mean P*, its skewness, the wall crystal and mu(I) move?"
profile: ci
base: E
set:
  /grains/solid_fraction: 0.48
vary:
  /collision/friction: [0.0, 0.1, 0.2, 0.4]
  /collision/beta0: [null, 0.4, 0.4, 0.4]  # Walton's sticking restitution, needed once mu > 0
combine: zip
seeds: [1, 2, 3]
length: {t_star: 20, transient: 8}
measure: [order]
plot: [P_star, skewness, crystalline_fraction, mu]
