# Measurements: run.h5 -> measure-gr / measure-order / spectra -> *.h5


rule measure_gr:
    input:
        scene=_scene,
        run=f"{RES}/{{profile}}/{{run}}/run.h5",
    output:
        f"{RES}/{{profile}}/{{run}}/gr.h5",
    log:
        f"{RES}/{{profile}}/{{run}}/logs/gr.log",
    benchmark:
        f"{RES}/{{profile}}/{{run}}/benchmarks/gr.tsv"
    params:
        prog=prog("measure-gr"),
    resources:
        runtime=60,
        mem_mb=4000,
    shell:
        "{params.prog} --config {input.scene} --in {input.run} --out {output} > {log} 2>&1"


rule measure_order:
    input:
        scene=_scene,
        run=f"{RES}/{{profile}}/{{run}}/run.h5",
    output:
        f"{RES}/{{profile}}/{{run}}/order.h5",
    log:
        f"{RES}/{{profile}}/{{run}}/logs/order.log",
    benchmark:
        f"{RES}/{{profile}}/{{run}}/benchmarks/order.tsv"
    params:
        prog=prog("measure-order"),
    resources:
        runtime=120,
        mem_mb=8000,
    shell:
        "{params.prog} --config {input.scene} --in {input.run} --out {output} > {log} 2>&1"


rule spectra:
    input:
        scene=_scene,
        run=f"{RES}/{{profile}}/{{run}}/run.h5",
    output:
        f"{RES}/{{profile}}/{{run}}/spectra.h5",
    log:
        f"{RES}/{{profile}}/{{run}}/logs/spectra.log",
    benchmark:
        f"{RES}/{{profile}}/{{run}}/benchmarks/spectra.tsv"
    params:
        prog=prog("spectra"),
    resources:
        runtime=30,
        mem_mb=2000,
    shell:
        "{params.prog} --config {input.scene} --in {input.run} --out {output} > {log} 2>&1"
