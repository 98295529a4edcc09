"""Reports: the thesis's tables beside fibrerun's, and its figures regenerated from results."""
