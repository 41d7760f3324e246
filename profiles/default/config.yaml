# Makes a bare `snakemake all` work: local execution on every core, commands shown, failed outputs removed.
cores: all
printshellcmds: true
rerun-incomplete: true
keep-going: false
show-failed-logs: true
