# The --slurm tests need a real SLURM: a one-node cluster on localhost (scripts/slurm-localhost.sh).
bash "$(dirname "$0")/../../scripts/slurm-localhost.sh"
