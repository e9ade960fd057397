# A movie of a run's cell, on request: results/<profile>/<run>/movie.mp4 (and its poster, the first
# frame as a PNG). The report asks for run E's (REPORT_MOVIE_RUN).
#   snakemake --cores 1 results/ci/E/movie.mp4

REPORT_MOVIE_RUN = "E"  # the run of Fig 9, whose crystal forms at the wall

rule movie:
    input:
        run=f"{RES}/{{profile}}/{{run}}/run.h5",
        order=f"{RES}/{{profile}}/{{run}}/order.h5",
        script=f"{SCRIPTS}/movie.py",
        code=code("movie.py"),
    output:
        movie=f"{RES}/{{profile}}/{{run}}/movie.mp4",
        poster=f"{RES}/{{profile}}/{{run}}/movie-poster.png",
    log:
        f"{RES}/{{profile}}/{{run}}/logs/movie.log",
    benchmark:
        f"{RES}/{{profile}}/{{run}}/benchmarks/movie.tsv"
    shell:
        f"MPLBACKEND=Agg {PY} {{input.script}} --run {{input.run}} --order {{input.order}} --out {{output.movie}} "
        "--poster {output.poster} > {log} 2>&1"
