/* Register-level drivers behind wf_hal; every wait loop is bounded so a dead bus cannot hang the loop. */
#include "firmware/avr/wf_avr_hal.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>

/** I2C clock, Hz. */
#define WF_TWI_HZ 400000UL
/** Iterations before a TWI or SPI wait gives up (~ms at 16 MHz). */
#define WF_BUS_SPINS 20000u
/** USART1 receive ring buffer, bytes (power of two). */
#define WF_RX_RING 128u
/** Timer0 compare value for a 1 ms tick at prescaler 64. */
#define WF_TIMER0_TOP ((uint8_t)(F_CPU / 64UL / 1000UL - 1UL))

static volatile uint32_t g_ms;
static volatile uint8_t g_rx[WF_RX_RING];
static volatile uint8_t g_rx_head;
static volatile uint8_t g_rx_tail;

ISR(TIMER0_COMPA_vect) { ++g_ms; }

ISR(USART1_RX_vect) {
  const uint8_t b = UDR1;
  const uint8_t next = (uint8_t)((g_rx_head + 1u) & (WF_RX_RING - 1u));
  if (next != g_rx_tail) { /* on overflow the byte is dropped; the packet layer counts the damage */
    g_rx[g_rx_head] = b;
    g_rx_head = next;
  }
}

static uint32_t avr_millis(void* ctx) {
  (void)ctx;
  uint8_t s = SREG;
  cli();
  const uint32_t v = g_ms;
  SREG = s;
  return v;
}

/** Waits for TWINT; returns the TWI status bits, or 0xFF on timeout. */
static uint8_t twi_wait(void) {
  for (uint16_t i = 0; i < WF_BUS_SPINS; ++i) {
    if (TWCR & (1 << TWINT)) return (uint8_t)(TWSR & 0xF8u);
  }
  return 0xFFu;
}

static uint8_t twi_start(uint8_t sla) {
  TWCR = (1 << TWINT) | (1 << TWSTA) | (1 << TWEN);
  const uint8_t st = twi_wait();
  if (st != 0x08u && st != 0x10u) return 1;
  TWDR = sla;
  TWCR = (1 << TWINT) | (1 << TWEN);
  const uint8_t ack = twi_wait();
  return (uint8_t)!(ack == 0x18u || ack == 0x40u); /* SLA+W ACK or SLA+R ACK */
}

static void twi_stop(void) { TWCR = (1 << TWINT) | (1 << TWSTO) | (1 << TWEN); }

static wf_hal_status avr_i2c(void* ctx, uint8_t addr, const uint8_t* w, uint8_t nw, uint8_t* r, uint8_t nr) {
  (void)ctx;
  wf_hal_status st = 0;
  if (nw > 0u) {
    if (twi_start((uint8_t)(addr << 1))) {
      st = 1;
      goto done;
    }
    for (uint8_t i = 0; i < nw; ++i) {
      TWDR = w[i];
      TWCR = (1 << TWINT) | (1 << TWEN);
      if (twi_wait() != 0x28u) {
        st = 1;
        goto done;
      }
    }
  }
  if (nr > 0u) {
    if (twi_start((uint8_t)((addr << 1) | 1u))) {
      st = 1;
      goto done;
    }
    for (uint8_t i = 0; i < nr; ++i) {
      const uint8_t last = (uint8_t)(i + 1u == nr);
      TWCR = (uint8_t)((1 << TWINT) | (1 << TWEN) | (last ? 0 : (1 << TWEA)));
      const uint8_t s = twi_wait();
      if (s != (last ? 0x58u : 0x50u)) {
        st = 1;
        goto done;
      }
      r[i] = TWDR;
    }
  }
done:
  twi_stop();
  return st;
}

static wf_hal_status avr_spi(void* ctx, const uint8_t* tx, uint8_t* rx, uint8_t n) {
  (void)ctx;
  wf_hal_status st = 0;
  PORTB &= (uint8_t)~(1 << PB0);
  for (uint8_t i = 0; i < n; ++i) {
    SPDR = tx[i];
    uint16_t spins = 0;
    while (!(SPSR & (1 << SPIF)) && ++spins < WF_BUS_SPINS) {
    }
    if (spins >= WF_BUS_SPINS) st = 1;
    const uint8_t b = SPDR;
    if (rx) rx[i] = b;
  }
  PORTB |= (uint8_t)(1 << PB0);
  return st;
}

static void avr_uart_write(void* ctx, const uint8_t* data, size_t n) {
  (void)ctx;
  for (size_t i = 0; i < n; ++i) {
    while (!(UCSR1A & (1 << UDRE1))) {
    }
    UDR1 = data[i];
  }
}

static int16_t avr_uart_read(void* ctx) {
  (void)ctx;
  if (g_rx_tail == g_rx_head) return -1;
  const uint8_t b = g_rx[g_rx_tail];
  g_rx_tail = (uint8_t)((g_rx_tail + 1u) & (WF_RX_RING - 1u));
  return b;
}

void wf_avr_hal_init(wf_hal* hal, uint32_t baud) {
  /* Timer0: CTC, prescaler 64, 1 ms. */
  TCCR0A = (1 << WGM01);
  TCCR0B = (1 << CS01) | (1 << CS00);
  OCR0A = WF_TIMER0_TOP;
  TIMSK0 = (1 << OCIE0A);
  /* TWI master. */
  TWSR = 0;
  TWBR = (uint8_t)((F_CPU / WF_TWI_HZ - 16UL) / 2UL);
  /* SPI master, mode 3, F_CPU/16; SS (PB0) as chip select, idle high. */
  DDRB |= (1 << PB0) | (1 << PB1) | (1 << PB2);
  PORTB |= (1 << PB0);
  SPCR = (1 << SPE) | (1 << MSTR) | (1 << CPOL) | (1 << CPHA) | (1 << SPR0);
  /* USART1 8N1, double speed. */
  UCSR1A = (1 << U2X1);
  UBRR1 = (uint16_t)((F_CPU + 4UL * baud) / (8UL * baud) - 1UL);
  UCSR1C = (1 << UCSZ11) | (1 << UCSZ10);
  UCSR1B = (1 << RXEN1) | (1 << TXEN1) | (1 << RXCIE1);
  hal->ctx = 0;
  hal->i2c_transfer = avr_i2c;
  hal->spi_transfer = avr_spi;
  hal->uart_write = avr_uart_write;
  hal->uart_read = avr_uart_read;
  hal->millis = avr_millis;
  set_sleep_mode(SLEEP_MODE_IDLE);
  sei();
}

void wf_avr_idle(void) { sleep_mode(); }

void wf_avr_halt(void) {
  cli();
  sleep_enable();
  sleep_cpu();
}
