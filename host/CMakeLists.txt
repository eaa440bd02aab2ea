# host/: host-side code that drives the chip or talks to the capsule and belt; depends on model/ and
# golden/ (docs/architecture.md). chip_driver: run data -> registers + chip records -> fixed model;
# link: the host end of the belt link (stream decoding, serial ports, capture, replay, live localizer).
wf_add_present_subdirs()
