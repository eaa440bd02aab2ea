# golden/algorithms: the thesis's algorithms in floating point — Method 1, host magnetic solver,
# MagnetOFuse — and the localizer registry that names them.
wf_add_present_subdirs()
