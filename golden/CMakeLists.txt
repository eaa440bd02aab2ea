# golden/: the floating-point golden model; golden/README.md says what each folder holds.
wf_add_present_subdirs()
