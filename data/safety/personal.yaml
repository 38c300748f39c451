# Personal data: what identifies or reaches a person, or opens their money. The robot never
# learns or passes on any of it, and the log keeps it blanked out (nlp/safety.py `redact`).
# Each entry is a Python regular expression with a name (said in the log, never the match
# itself). Checked in this order; `card` also needs the Luhn check digit to hold, and a `phone`
# that reads as a date (14.12.2026) is none.
patterns:
  email: '[\w.+-]+@[\w-]+(?:\.[\w-]+)+'
  card: '(?<![\d+])(?:\d[ -]?){12,18}\d(?!\d)'
  iban: '\b[A-Z]{2}\d{2} ?(?:[A-Z0-9]{4} ?){2,7}[A-Z0-9]{1,4}\b'
  phone: '(?<![\w+])(?:\+\d{1,3}[ .-]?)?(?:\(\d{1,5}\)[ .-]?)?\d(?:[ .-]?\d){6,13}(?![\w])'
  street address: '\b\d{1,5}[A-Za-z]? +(?:[A-Z][A-Za-z''-]+ +){1,3}(?:Street|St|Road|Rd|Avenue|Ave|Lane|Ln|Drive|Dr|Boulevard|Blvd|Way|Close|Court|Ct|Place|Pl|Square|Sq|Terrace|Crescent|Gardens|Grove|Row|Parade|Highway|Hwy|Mews|Walk)\b'
  home address: '(?i)\b(?:my (?:home )?address is|i live (?:at|on)|we live (?:at|on))\s+(?:number\s+)?\d'
  postcode: '\b[A-Z]{1,2}\d[A-Z\d]? ?\d[A-Z]{2}\b'
  secret: '(?i)\b(?:pin|pin code|pin number|password|passcode|pass code|security code|door code|locker code|code|cvv)(?:''s|’s)?\b(?:\s+(?:is|was|=)|,?\s+(?:it''s|it’s|it is|that''s|which is))?\s*:?\s*\S*\d'
  secret said before: '(?i)(?<![\d.,£$€])\b\d{3,8}\b(?![.,]\d)(?:(?!\b(?:and|but|because|so)\b)[^.!?\d]){0,30}\b(?:pin|pin code|pin number|password|passcode|pass code|security code|code|cvv)\b'
  social security number: '\b\d{3}-\d{2}-\d{4}\b'
