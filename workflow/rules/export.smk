# Looking at a configuration: GSD (OVITO) and XDMF (ParaView), by file name:
#   snakemake --cores 1 results/ci/E/run.gsd     # every snapshot of run.h5
#   snakemake --cores 1 results/ci/E/init.gsd    # the initial packing
#   snakemake --cores 1 results/ci/E/run.xdmf    # sidecar beside run.h5


rule export_gsd:
    input:
        f"{RES}/{{profile}}/{{run}}/{{stage}}.h5",
    output:
        f"{RES}/{{profile}}/{{run}}/{{stage}}.gsd",
    log:
        f"{RES}/{{profile}}/{{run}}/logs/{{stage}}-gsd.log",
    params:
        script=f"{SCRIPTS}/export_gsd.py",
        code=code("export_gsd.py"),
    shell:
        f"{PY} {{params.script}} {{input}} {{output}} > {{log}} 2>&1"


rule xdmf:
    input:
        f"{RES}/{{profile}}/{{run}}/{{stage}}.h5",
    output:
        f"{RES}/{{profile}}/{{run}}/{{stage}}.xdmf",
    log:
        f"{RES}/{{profile}}/{{run}}/logs/{{stage}}-xdmf.log",
    params:
        script=f"{SCRIPTS}/xdmf.py",
        code=code("xdmf.py"),
    shell:
        f"{PY} {{params.script}} {{input}} {{output}} > {{log}} 2>&1"
