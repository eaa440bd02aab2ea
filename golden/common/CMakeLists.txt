# golden/common: what every golden library shares — sample records, configuration, run-directory files.
wf_add_present_subdirs()
