// Reads an MCAP file of `frames mcap` with @mcap/core (stream reader with CRC validation, then
// the indexed reader over the summary) and checks it against `frames --json stats` of the
// record: the data-section and summary CRCs (recomputed here with zlib), the chunks' CRCs,
// one flatbuffer channel per payload type with the binary schema, the Foxglove JSON channels,
// and every message count.
//   node mcap_check.cjs NODE_DIR FILE.mcap STATS.jsonl
"use strict";
const assert = require("node:assert/strict");
const fs = require("node:fs");
const path = require("node:path");
const zlib = require("node:zlib");

const [nodeDir, file, statsFile] = process.argv.slice(2);
const requireTest = require("node:module").createRequire(path.join(nodeDir, "package.json"));
const { McapIndexedReader, McapStreamReader } = requireTest("@mcap/core");
const { loadDecompressHandlers } = requireTest("@mcap/support");
const { FileHandleReadable } = requireTest("@mcap/nodejs");

// The JSON channel each payload type gives, one message per frame.
const derived = {
  RobotState: "/tf",
  Terrain: "/terrain",
  ElevationMap: "/elevation_map",
  Footholds: "/footholds",
  SwingTrajectories: "/swing",
  MotionPlan: "/com_plan",
  ContactSchedule: "/support",
};
const schemaOf = {
  "/tf": "foxglove.FrameTransforms",
  "/terrain": "foxglove.Grid",
  "/elevation_map": "foxglove.Grid",
  "/robot/collision": "foxglove.SceneUpdate",
  "/footholds": "foxglove.SceneUpdate",
  "/swing": "foxglove.SceneUpdate",
  "/com_plan": "foxglove.SceneUpdate",
  "/support": "foxglove.SceneUpdate",
};

async function main() {
  const stats = fs.readFileSync(statsFile, "utf8").trim().split("\n").map((l) => JSON.parse(l))
    .filter((s) => s.type !== "all");
  const expected = new Map();
  for (const s of stats) {
    expected.set(`/frames/${s.type}`, s.frames);
    if (derived[s.type]) expected.set(derived[s.type], s.frames);
  }
  if (expected.has("/tf")) expected.set("/robot/collision", 1);

  const decompressHandlers = await loadDecompressHandlers();
  const bytes = fs.readFileSync(file);

  // Every record in file order, chunk CRCs validated by the reader.
  const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  stream.append(bytes);
  const streamCounts = new Map();
  const channels = new Map();
  let record, dataEnd, footer, header;
  while ((record = stream.nextRecord()) !== undefined) {
    if (record.type === "Header") header = record;
    if (record.type === "Channel") channels.set(record.id, record);
    if (record.type === "Message") {
      const topic = channels.get(record.channelId).topic;
      streamCounts.set(topic, (streamCounts.get(topic) ?? 0) + 1);
      const channel = channels.get(record.channelId);
      if (channel.messageEncoding === "json") {
        const message = JSON.parse(Buffer.from(record.data).toString("utf8"));  // strict JSON
        if (channel.topic === "/terrain" || channel.topic === "/elevation_map") {
          // A grid's bytes: rows of row_stride, as many rows as cells / column_count.
          const data = Buffer.from(message.data, "base64");
          assert.equal(message.cell_stride, 4 * message.fields.length, channel.topic);
          assert.equal(data.length % message.row_stride, 0, channel.topic);
        }
      } else {
        // The Frame FlatBuffer without its length prefix: root offset, then "STRD".
        assert.equal(Buffer.from(record.data.subarray(4, 8)).toString(), "STRD", channel.topic);
      }
    }
    if (record.type === "DataEnd") dataEnd = record;
    if (record.type === "Footer") footer = record;
  }
  assert.ok(stream.done(), "the stream reader did not reach the end magic");
  assert.equal(header.library, "stride");
  // Data End is 13 bytes (opcode, length, CRC) right before the summary.
  const dataEndAt = Number(footer.summaryStart) - 13;
  assert.equal(bytes[dataEndAt], 0x0f, "Data End record expected before the summary");
  assert.equal(dataEnd.dataSectionCrc, zlib.crc32(bytes.subarray(0, dataEndAt)), "data section CRC");
  assert.equal(footer.summaryCrc, zlib.crc32(bytes.subarray(Number(footer.summaryStart),
    bytes.length - 8 - 4)), "summary CRC");

  // The summary: schemas, channels, statistics, chunk indexes, and messages through it.
  const handle = await fs.promises.open(file, "r");
  const reader = await McapIndexedReader.Initialize({
    readable: new FileHandleReadable(handle), decompressHandlers });
  assert.ok(reader.chunkIndexes.length > 0, "no chunk");
  const topics = new Map([...reader.channelsById.values()].map((c) => [c.topic, c]));
  assert.deepEqual([...topics.keys()].sort(), [...expected.keys()].sort(), "channel list");
  const indexedCounts = new Map();
  for await (const m of reader.readMessages()) {
    const topic = reader.channelsById.get(m.channelId).topic;
    indexedCounts.set(topic, (indexedCounts.get(topic) ?? 0) + 1);
  }
  for (const [topic, n] of expected) {
    const c = topics.get(topic);
    const schema = reader.schemasById.get(c.schemaId);
    if (topic.startsWith("/frames/")) {
      assert.equal(c.messageEncoding, "flatbuffer", topic);
      assert.equal(schema.encoding, "flatbuffer", topic);
      assert.equal(schema.name, "stride.fb.Frame", topic);
      assert.equal(Buffer.from(schema.data.subarray(4, 8)).toString(), "BFBS", "binary schema");
    } else {
      assert.equal(c.messageEncoding, "json", topic);
      assert.equal(schema.encoding, "jsonschema", topic);
      assert.equal(schema.name, schemaOf[topic], topic);
      JSON.parse(Buffer.from(schema.data).toString("utf8"));
    }
    assert.equal(streamCounts.get(topic) ?? 0, n, `${topic}: messages in the file`);
    assert.equal(indexedCounts.get(topic) ?? 0, n, `${topic}: messages through the index`);
    assert.equal(Number(reader.statistics.channelMessageCounts.get(c.id)), n,
      `${topic}: statistics`);
  }
  const total = stats.reduce((a, s) => a + s.frames, 0);
  assert.equal(Number(reader.statistics.messageCount),
    [...expected.values()].reduce((a, b) => a + b, 0));
  await handle.close();
  console.log(`${path.basename(file)}: ${reader.chunkIndexes.length} chunks, ${topics.size} ` +
    `channels, ${reader.statistics.messageCount} messages (${total} frames), CRCs good`);
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
