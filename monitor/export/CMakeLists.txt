# quad_mcap_csv: a run's CSVs made again from its run.mcap (quad/monitor/mcap_playback.h).
quad_process(quad_mcap_csv SOURCES mcap_csv_main.cc LIBS quad_mcap_recording)
