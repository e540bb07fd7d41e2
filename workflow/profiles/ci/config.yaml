# snakemake --profile workflow/profiles/ci : the CI-sized rebuild on two cores.
cores: 2
configfile: config/ci.yaml
printshellcmds: true
