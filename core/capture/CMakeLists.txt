# core/capture: real sensor input from packet captures (docs/formats.md "Packet
# captures"): our own pcap / pcapng reader, Ethernet / VLAN / Linux cooked link layers,
# IPv4 UDP with fragment reassembly, and the Velodyne and Ouster packet decoders that
# turn the datagrams into time-stamped LiDAR frames. Qt-free like the rest of core.
waterline_core_module(capture
  DEPS wl_io wl_geometry wl_common
  LIBS Eigen3::Eigen nlohmann_json::nlohmann_json)
