// The score language parser, part 4: the progression stream (§6) and the monitor's contact
// program (§2.3, §2.2.4).
#include "notation/parser_impl.hpp"
#include "notation/words.hpp"

namespace labansim::notation::detail {

m::ProgressionStream Parser::progression_block() {
  next();  // 'progression'
  m::ProgressionStream p;
  block("the progression block", [&] {
    if (!peek_word("agent")) {
      fail(peek(), "expected a progression instruction", "'agent' or '}'");
    }
    auto scope = enter("progression", p.instructions.size());
    p.instructions.push_back(progression_instruction());
  });
  return p;
}

m::ProgressionInstruction Parser::progression_instruction() {
  mark(next().offset);  // 'agent'
  m::ProgressionInstruction pi;
  mark("agent", peek().offset);
  if (peek_word("whole") && peek_word("body", 1)) {
    next();
    next();
    pi.agent = m::WholeBody{};
  } else {
    pi.agent = joint("the agent (a joint or 'whole body')");
  }
  expect_word("start", "expected the start time of the progression instruction");
  mark("start", peek().offset);
  pi.start = rational("the start time");
  pi.action = concurrency_body();
  return pi;
}

m::ContactProgram Parser::contacts_block() {
  next();  // 'contacts'
  m::ContactProgram cp;
  block("the contacts block", [&] {
    if (!peek_word("contact")) fail(peek(), "expected a contact sign", "'contact' or '}'");
    auto scope = enter("contact", cp.signs.size());
    cp.signs.push_back(contact_sign());
  });
  return cp;
}

m::ContactSign Parser::contact_sign() {
  mark(next().offset);  // 'contact'
  m::ContactSign cs;
  expect_word("at", "expected the time of the contact sign");
  mark("time", peek().offset);
  cs.time = rational("the contact time");
  block("the contact sign", [&] {
    auto scope = enter("pair", cs.contacts.size());
    cs.contacts.push_back(contact());
  });
  return cs;
}

m::Contact Parser::contact() {
  m::Contact c;
  mark(peek().offset);
  if (accept("person")) {
    m::HumanObject h;
    mark("person", peek().offset);
    h.person = name("the person (a figure name)");
    h.place = surface();
    c.object = std::move(h);
  } else if (accept("object")) {
    if (peek().kind != TokenKind::string) {
      fail(peek(), "expected a description of the auxiliary object", "a string such as \"floor\"");
    }
    c.object = m::AuxiliaryObject{unquote(next().text)};
  } else {
    fail(peek(), "expected the object of a contact", "'person', 'object' or '}'");
  }
  c.relation.kind =
      one_of<m::RelationKind>(words::kRelation, "expected the relation of the contact",
                              "'relate', 'near', 'touch', 'support' or 'passive'");
  while (true) {
    if (accept("in")) {
      expect_word("passing", "expected 'in passing'");
      c.relation.modifiers.push_back(m::ContactModifier::in_passing);
    } else if (accept("maintain")) {
      c.relation.modifiers.push_back(m::ContactModifier::maintain);
    } else if (accept("slide")) {
      c.relation.modifiers.push_back(m::ContactModifier::slide);
    } else if (accept("surround")) {
      c.relation.modifiers.push_back(m::ContactModifier::surround);
    } else {
      break;
    }
  }
  return c;
}

m::Vector Parser::vector3(std::string_view what) {
  expect(TokenKind::lparen, "expected '(' to open " + std::string(what), "'('");
  m::Vector v;
  v.x = real("the x coordinate");
  expect(TokenKind::comma, "expected ',' between vector coordinates", "','");
  v.y = real("the y coordinate");
  expect(TokenKind::comma, "expected ',' between vector coordinates", "','");
  v.z = real("the z coordinate");
  expect(TokenKind::rparen, "expected ')' to close a vector", "')'");
  return v;
}

// `object "name" bar from (x, y, z) to (x, y, z) radius r` or `object "name" box centre
// (x, y, z) size (x, y, z)`: an auxiliary object in the room (docs/language.md).
m::ObjectDeclaration Parser::object_declaration(std::size_t index) {
  auto scope = enter("object", index);
  mark(peek().offset);
  next();  // 'object'
  m::ObjectDeclaration o;
  if (peek().kind != TokenKind::string) {
    fail(peek(), "expected the name of the object as a string", "a string such as \"the barre\"");
  }
  mark("name", peek().offset);
  o.name = unquote(next().text);
  if (accept("bar")) {
    m::BarObject bar;
    expect_word("from", "expected 'from' and the first end of the bar");
    mark("from", peek().offset);
    bar.from = vector3("the first end of the bar");
    expect_word("to", "expected 'to' and the second end of the bar");
    mark("to", peek().offset);
    bar.to = vector3("the second end of the bar");
    expect_word("radius", "expected 'radius' and the radius of the bar");
    mark("radius", peek().offset);
    bar.radius = real("the radius of the bar");
    o.shape = bar;
  } else if (accept("box")) {
    m::BoxObject box;
    expect_word("centre", "expected 'centre' and the centre of the box");
    mark("centre", peek().offset);
    box.centre = vector3("the centre of the box");
    expect_word("size", "expected 'size' and the edge lengths of the box");
    mark("size", peek().offset);
    box.size = vector3("the edge lengths of the box");
    o.shape = box;
  } else {
    fail(peek(), "expected the shape of the object", "'bar' or 'box'");
  }
  return o;
}

}  // namespace labansim::notation::detail
