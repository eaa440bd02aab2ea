# golden/experiments: what measures the algorithms — track evaluation and the thesis's experiments.
wf_add_present_subdirs()
