#!/usr/bin/env python3
"""Writes a rosbag2 SQLite3 bag folder (metadata.yaml and one .db3, the
tables rosbag2_storage_default_plugins creates) from ros1_to_ros2.mjs's
JSON lines of CDR messages, with Python's standard sqlite3 module only.

Usage: write_db3.py IN.jsonl OUT_DIR"""
import base64
import json
import os
import sqlite3
import sys


def main(jsonl, out_dir):
    os.makedirs(out_dir, exist_ok=True)
    name = os.path.basename(os.path.normpath(out_dir)) + "_0.db3"
    path = os.path.join(out_dir, name)
    if os.path.exists(path):
        os.remove(path)
    db = sqlite3.connect(path)
    db.executescript("""
        CREATE TABLE schema(schema_version INTEGER PRIMARY KEY, ros_distro TEXT NOT NULL);
        CREATE TABLE metadata(id INTEGER PRIMARY KEY, metadata_version INTEGER NOT NULL, metadata TEXT NOT NULL);
        CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL,
                            serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL,
                            type_description_hash TEXT NOT NULL);
        CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp INTEGER NOT NULL,
                              data BLOB NOT NULL);
        CREATE INDEX timestamp_idx ON messages (timestamp ASC);
        INSERT INTO schema VALUES (4, 'humble');
    """)
    topics, counts, first, last = {}, {}, None, None
    with open(jsonl) as f:
        for line in f:
            m = json.loads(line)
            if m["topic"] not in topics:
                topics[m["topic"]] = (len(topics) + 1, m["type"])
                db.execute("INSERT INTO topics VALUES (?, ?, ?, 'cdr', '', '')",
                           (len(topics), m["topic"], m["type"]))
            t = int(m["timestamp"])
            first = t if first is None else min(first, t)
            last = t if last is None else max(last, t)
            counts[m["topic"]] = counts.get(m["topic"], 0) + 1
            db.execute("INSERT INTO messages (topic_id, timestamp, data) VALUES (?, ?, ?)",
                       (topics[m["topic"]][0], t, base64.b64decode(m["data"])))
    db.commit()
    db.close()
    with open(os.path.join(out_dir, "metadata.yaml"), "w") as f:
        f.write("rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: sqlite3\n")
        f.write(f"  duration:\n    nanoseconds: {last - first}\n")
        f.write(f"  starting_time:\n    nanoseconds_since_epoch: {first}\n")
        f.write(f"  message_count: {sum(counts.values())}\n  topics_with_message_count:\n")
        for topic, (_, type_) in topics.items():
            f.write(f"    - topic_metadata:\n        name: {topic}\n        type: {type_}\n"
                    f"        serialization_format: cdr\n        offered_qos_profiles: ''\n"
                    f"      message_count: {counts[topic]}\n")
        f.write(f"  compression_format: ''\n  compression_mode: ''\n  relative_file_paths:\n    - {name}\n")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
