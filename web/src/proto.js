// The wire messages, from the descriptor build.mjs generates from proto/tunnelsight.proto.
// Field names are the .proto's own (snake_case). 64-bit integers come back as numbers (or Long
// objects where the bundle finds `long`): read them through num().
import protobuf from 'protobufjs/light.js';
import descriptor from 'tunnelsight:proto';

const root = protobuf.Root.fromJSON(descriptor);
export const Envelope = root.lookupType('tunnelsight.v1.Envelope');
export const ErrorCode = root.lookupEnum('tunnelsight.v1.ErrorCode').valuesById;
export const Axis = root.lookupEnum('tunnelsight.v1.Axis').values;
export const Follow = root.lookupEnum('tunnelsight.v1.Follow').values;
export const Encoding = root.lookupEnum('tunnelsight.v1.Encoding').values;

/** A 64-bit field (Long or number) as a JS number. */
export function num(v) {
  if (v && typeof v === 'object' && typeof v.toNumber === 'function') return v.toNumber();
  return Number(v);
}

/** True when an `optional` (or message) field was sent: absent ones read as null from the prototype. */
export function has(message, field) {
  return message != null && Object.prototype.hasOwnProperty.call(message, field) && message[field] != null;
}

/** A bytes field of little-endian float32 values as a Float32Array (copied when misaligned). */
export function float32s(bytes) {
  if (bytes.byteOffset % 4 === 0) return new Float32Array(bytes.buffer, bytes.byteOffset, bytes.byteLength / 4);
  return new Float32Array(bytes.slice().buffer);
}
