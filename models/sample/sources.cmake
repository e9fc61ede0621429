# the sample generator's targets
