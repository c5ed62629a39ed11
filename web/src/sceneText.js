// The scene as the editor holds it: text. Syntax errors and the server's JSON
// Pointers are mapped to the lines they name, and the controls write into the
// text in place (jsonc-parser's edits keep the rest of it as it was typed).
import { applyEdits, findNodeAtLocation, modify, parse, parseTree, printParseErrorCode } from "jsonc-parser";

const kStrict = { disallowComments: true, allowTrailingComma: false, allowEmptyContent: false };

// The 1-based line of a character offset.
export function lineOfOffset(text, offset) {
  let line = 1;
  for (let i = 0; i < offset && i < text.length; ++i) if (text.charCodeAt(i) === 10) ++line;
  return line;
}

// jsonc-parser's error codes in words. "after": the token is missing, so the
// error belongs where it should have been, just after the text before it,
// not at the next token (which may be lines further on).
const kSyntaxMessages = {
  InvalidSymbol: { text: "this is not a JSON value (strings take double quotes; true, false, null are lower case)" },
  InvalidNumberFormat: { text: "this is not a JSON number" },
  PropertyNameExpected: { text: "a member name in double quotes is expected here",
                          afterComma: "JSON allows no comma after the last member" },
  ValueExpected: { text: "a value is expected here", afterComma: "JSON allows no comma after the last element" },
  ColonExpected: { text: "a colon (:) is missing after the member name", after: true },
  CommaExpected: { text: "a comma is missing after this", after: true },
  CloseBraceExpected: { text: "a closing } is missing after this", after: true },
  CloseBracketExpected: { text: "a closing ] is missing after this", after: true },
  EndOfFileExpected: { text: "text after the end of the scene" },
  InvalidCommentToken: { text: "JSON has no comments" },
  UnexpectedEndOfComment: { text: "JSON has no comments" },
  UnexpectedEndOfString: { text: "the string is not closed (a \" is missing)" },
  UnexpectedEndOfNumber: { text: "the number ends too early" },
  InvalidUnicode: { text: "not a valid \\u escape" },
  InvalidEscapeCharacter: { text: "not a valid escape after \\" },
  InvalidCharacter: { text: "a control character (a tab or a line break) inside a string: write it as \\t or \\n" },
};

// The offset just after the last character before offset that is not white space.
function endOfPreviousToken(text, offset) {
  let at = offset;
  while (at > 0 && /\s/.test(text[at - 1])) --at;
  return at;
}

// JSON syntax errors as [{line, column, message}], empty for valid JSON: a
// missing comma, colon or bracket is placed at the end of what precedes it.
export function syntaxErrors(text) {
  const errors = [];
  parse(text, errors, kStrict);
  return errors.map((e) => {
    const code = printParseErrorCode(e.error);
    const known = kSyntaxMessages[code] || { text: code };
    // "after this": the last character of what precedes the missing token.
    const previous = endOfPreviousToken(text, e.offset) - 1;
    // A trailing comma: the comma is the mistake, and it is marked.
    const trailingComma = known.afterComma && previous >= 0 && text[previous] === ",";
    const at = known.after || trailingComma ? Math.max(previous, 0) : e.offset;
    const line = lineOfOffset(text, at);
    const lineStart = text.lastIndexOf("\n", at - 1) + 1;
    return { line, column: at - lineStart + 1, message: trailingComma ? known.afterComma : known.text };
  });
}

// "/objects/0/material/kd" as ["objects", 0, "material", "kd"] (RFC 6901).
export function pointerSegments(pointer) {
  if (!pointer) return [];
  return pointer.slice(1).split("/").map((s) => {
    const token = s.replace(/~1/g, "/").replace(/~0/g, "~");
    return /^(0|[1-9][0-9]*)$/.test(token) ? Number(token) : token;
  });
}

// The line a JSON Pointer names: the line of its member's key (or of the
// array element); a pointer to something the text lacks (a missing required
// member) names its nearest ancestor that is there. Line 1 for the root.
export function lineOfPointer(text, pointer) {
  const root = parseTree(text, [], kStrict);
  if (!root) return 1;
  const segments = pointerSegments(pointer);
  for (let n = segments.length; n > 0; --n) {
    const node = findNodeAtLocation(root, segments.slice(0, n));
    if (node) {
      const at = node.parent && node.parent.type === "property" ? node.parent.offset : node.offset;
      return lineOfOffset(text, at);
    }
  }
  return lineOfOffset(text, root.offset);
}

// The text with the value at path set. A value that is there is replaced in
// place and nothing else is touched. A member that is missing is inserted
// after the last one, on a line of its own at that member's indentation
// where that member begins its line (jsonc-parser's own formatting would
// reformat every line the edit touches).
export function withValue(text, path, value) {
  const edits = modify(text, path, value, {});
  const root = parseTree(text, [], kStrict);
  // The object that gets the new member: the deepest part of path there is.
  let parent = null;
  for (let n = path.length - 1; root && n >= 0 && !parent; --n) parent = findNodeAtLocation(root, path.slice(0, n));
  return applyEdits(text, edits.map((edit) => tidyInsertion(text, parent, edit)));
}

function tidyInsertion(text, parent, edit) {
  const siblings = parent?.type === "object" ? parent.children || [] : [];
  if (edit.length !== 0 || !edit.content.startsWith(",") || siblings.length === 0) return edit;
  const last = siblings[siblings.length - 1];
  const lineStart = text.lastIndexOf("\n", last.offset - 1) + 1;
  const indent = text.slice(lineStart, last.offset);
  const separator = lineStart > 0 && /^[ \t]*$/.test(indent) ? `,\n${indent}` : ", ";
  return { ...edit, content: separator + edit.content.slice(1) };
}

// The parsed scene, or null where the text is not valid JSON.
export function parsedScene(text) {
  if (syntaxErrors(text).length > 0) return null;
  return JSON.parse(text);
}
