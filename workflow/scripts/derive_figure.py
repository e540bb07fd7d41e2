"""Snakemake script: make one figure's artifact from another's runs (thin wrapper).

For figures that share simulations through the DAG (Fig. 4.4 uses Fig. 4.3's runs): the
figure module's ``derive`` turns the input artifact into this figure's artifact.
"""

from fibrepro.artifacts import read_dataset, write_dataset
from fibrepro.figures import figure_module

write_dataset(figure_module(snakemake.params.figure).derive(read_dataset(snakemake.input.runs)),
              snakemake.output[0])
