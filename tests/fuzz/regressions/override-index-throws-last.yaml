channels:
  - name: a
#set channels.99999999999999999999=b
