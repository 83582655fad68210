# ts::stream (being written)
