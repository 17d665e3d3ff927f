"""Reads an MCAP log with the Python `mcap` reader and prints JSON: per topic the schema
name and encoding, the message encoding and the message count (every message and schema is
decoded as JSON on the way), and the /hub_loads `fz` series.

usage: read_mcap.py LOG
"""
import json
import sys

from mcap.reader import make_reader

topics = {}
fz = []
with open(sys.argv[1], "rb") as f:
    for schema, channel, message in make_reader(f).iter_messages():
        entry = topics.setdefault(channel.topic, {
            "schema": schema.name,
            "schema_encoding": schema.encoding,
            "message_encoding": channel.message_encoding,
            "schema_fields": sorted(json.loads(schema.data).get("properties", {})),
            "count": 0,
        })
        entry["count"] += 1
        data = json.loads(message.data)
        if channel.topic == "/hub_loads":
            fz.append(data["Fz"])
print(json.dumps({"topics": topics, "fz": fz}))
